#!/usr/bin/env bash
# Installs the Debian packages of scripts/debian-packages.txt that are missing, for the
# groups named on the command line (default: build run test), then checks node and npm.
# Does nothing (and says so) when everything is present.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
groups=("$@")
[ ${#groups[@]} -gt 0 ] || groups=(build run test)

wanted=()
while read -r name group _; do
  case "$name" in ''|'#'*) continue ;; esac
  for g in "${groups[@]}"; do [ "$g" = "$group" ] && wanted+=("$name"); done
done <"$here/debian-packages.txt"

missing=()
for p in "${wanted[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = installed ] || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#wanted[@]} packages of groups '${groups[*]}' are present."
else
  echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps: must run as root to apt-get install them (try: sudo $0 ${groups[*]})." >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

for tool in node npm; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "install-deps: '$tool' is not on PATH; install Node.js 20 (do not apt-get npm: it conflicts)." >&2
    exit 1
  fi
done
