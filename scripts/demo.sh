#!/usr/bin/env bash
# The main job: build the preview versions of the three thesis studies (chapter 10's
# fractalization study, chapter 11's simple and complex region-method studies) and serve each
# on its own port with its own SQLite database, printing the participant and admin URLs.
# A second run rebuilds nothing that is current. Ctrl-C stops the three servers.
#   scripts/demo.sh [PERCEPT] [PREVIEW_SCALE]      (defaults: build/release/cli/percept, 0.25)
# The full-size studies: percept study build stimuli_configs/<config>.json (docs/studies.md).
set -euo pipefail
percept=${1:-build/release/cli/percept}
scale=${2:-${PERCEPT_DEMO_PREVIEW:-0.25}}
bind=${PERCEPT_DEMO_BIND:-127.0.0.1}
base_port=${PERCEPT_DEMO_PORT:-8080}
"$percept" --version

studies=(fractalization regions-simple regions-complex)
configs=(fractalization_study region_methods_simple region_methods_complex)
for i in "${!studies[@]}"; do
  echo "demo: building ${studies[$i]} (preview ${scale})"
  "$percept" study build "stimuli_configs/${configs[$i]}.json" --preview "$scale" \
    --out "var/studies/${studies[$i]}-preview"
done

pids=()
stop() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  wait
}
trap stop EXIT INT TERM
mkdir -p var
for i in "${!studies[@]}"; do
  port=$((base_port + i))
  "$percept" serve "var/studies/${studies[$i]}-preview" --db "var/${studies[$i]}-preview.sqlite" \
    --bind "$bind" --port "$port" &
  pids+=($!)
done
sleep 1
echo
echo "demo: three studies are being served (Ctrl-C stops them):"
for i in "${!studies[@]}"; do
  url="http://${bind}:$((base_port + i))/"
  printf '  %-16s participants: %s   admin: %sadmin\n' "${studies[$i]}" "$url" "$url"
done
echo "demo: each admin secret is printed once, above, at its database's first start."
echo "demo: results: percept export --db var/<study>-preview.sqlite > responses.jsonl;" \
     "percept analyze responses.jsonl --manifest var/studies/<study>-preview/manifest.json --out report/"
wait
