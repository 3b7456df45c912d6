#!/usr/bin/env bash
# The main job: build the default stimuli and serve the study on http://127.0.0.1:8080 with its
# SQLite database (var/study.sqlite). Today that is the chapter-10 fractalization study; the two
# region-method studies of chapter 11 need `percept study build` (issue #9), named and skipped.
set -euo pipefail
percept=${1:-build/release/cli/percept}
"$percept" --version

study=var/studies/fractalization
"$percept" fractalize study stimuli_configs/fractalization_study.json --out "$study"
cp study_server/studies/fractalization.study.json "$study/study.json"

if ! "$percept" study --help >/dev/null 2>&1; then
  echo "demo: the region-method studies (chapter 11) are not built yet: 'percept study build'" \
       "joins render and the methods into a study (issue #9). 'percept render CONFIG' renders" \
       "one scene meanwhile (see README)."
fi

echo "demo: serving the fractalization study; open http://127.0.0.1:8080/ (Ctrl-C stops)."
exec "$percept" serve "$study" --db var/study.sqlite --bind 127.0.0.1 --port 8080
