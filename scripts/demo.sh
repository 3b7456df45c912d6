#!/usr/bin/env bash
# The main job: render the default stimuli, then serve the study on http://127.0.0.1:8080 with
# its SQLite database. Steps whose verbs are not built yet are named and skipped.
set -uo pipefail
percept=${1:-build/release/cli/percept}
"$percept" --version

missing=()
built() { "$percept" "$1" --help >/dev/null 2>&1; }
built render || missing+=("render (issue #5, #6)")
built fractalize || missing+=("fractalize (issue #7)")
built study || missing+=("study build (issue #9)")
built serve || missing+=("serve (issue #8)")

if [ ${#missing[@]} -gt 0 ]; then
  echo "demo: not built yet, so the demo cannot render or serve: ${missing[*]}"
  echo "demo: what exists now: 'make test' runs the test suite; '$percept --help' lists the verbs."
  exit 0
fi

set -e
mkdir -p var
for config in stimuli_configs/fractalization_study.json stimuli_configs/region_methods_simple.json \
              stimuli_configs/region_methods_complex.json; do
  "$percept" study build "$config" --preview --out var/studies
done
exec "$percept" serve var/studies --db var/study.sqlite --bind 127.0.0.1 --port 8080
