"""Item 4 of issue #10: the optical flow's cost against its accuracy on the exact motion.
Texture mapping moves the pattern exactly with the surface, so on its `raw` frames the exact
screen motion (motion_next) is the true flow: EPE of the flow itself. Runs every algorithm of
`percept metric temporal --flow` on the texture-mapped pitcher stimuli of a region_study.py
render (same frames, same masks) and reports time per frame pair against EPE.

usage: /usr/bin/python3 bench/temporal/flow_bench.py STUDY_OUT [--percept build/release/cli/percept]
"""
import argparse
import json
import pathlib
import subprocess

ALGORITHMS = ["dis_ultrafast", "dis_fast", "dis_medium", "farneback", "pcaflow", "dualtvl1",
              "deepflow"]
SCENES = ["pitcher_translation", "pitcher_rotation", "pitcher_zoom"]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("study")
    p.add_argument("--percept", default="build/release/cli/percept")
    p.add_argument("--method", default="texture_mapping")
    a = p.parse_args()
    study = pathlib.Path(a.study).resolve()
    items = []
    for scene in SCENES:
        src = json.loads((study / f"manifest_{scene}_raw.json").read_text())
        items += [i for i in src["items"] if i["group"] == a.method]
    manifest = study / f"manifest_flow_bench_{a.method}.json"
    manifest.write_text(json.dumps({"format": "percept-manifest/1", "study_id": "flow-bench",
                                    "config_hash": "", "items": items}))
    rows = []
    for algorithm in ALGORITHMS:
        out = study / "flow_bench" / algorithm
        subprocess.run([a.percept, "-q", "metric", "temporal", str(manifest), "--out", str(out),
                        "--flow", algorithm], check=True, capture_output=True, text=True)
        stimuli = json.loads((out / "temporal.json").read_text())["stimuli"]
        pairs = sum(s["frames"] - 1 for s in stimuli)
        seconds = sum(s["flow_seconds"] for s in stimuli)
        epe = {s["id"].split("-")[0]: s["epe_px"] for s in stimuli}
        motion = {s["id"].split("-")[0]: s["motion_px"] for s in stimuli}
        rel = sum(s["coherence"] for s in stimuli) / len(stimuli)
        rel_n = sum(s["coherence_normal"] for s in stimuli) / len(stimuli)
        rows.append((algorithm, 1000 * seconds / pairs, epe, rel, rel_n, motion))
    print("| flow | ms / pair | EPE px translation | rotation | zoom | mean relative EPE | "
          "mean relative normal EPE |")
    print("|---|---|---|---|---|---|---|")
    for algorithm, ms, epe, rel, rel_n, _ in rows:
        print(f"| {algorithm} | {ms:.1f} | " + " | ".join(f"{epe[s]:.3f}" for s in SCENES)
              + f" | {rel:.3f} | {rel_n:.3f} |")
    print("mean exact motion px: " + ", ".join(f"{s} {rows[0][5][s]:.2f}" for s in SCENES))


if __name__ == "__main__":
    main()
