#!/usr/bin/env python3
"""Time `percept study build` of a committed study config, or of some of its scenes.

    bench/study_build/time_study_build.py CONFIG [--scenes NAME,...] [--loop-seconds S]
        [--preview SCALE] [--percept build/release/cli/percept] [--keep DIR]

With --scenes, a trimmed copy of the config (and of its protocol: only the ranking tasks whose
items those scenes build) is built instead, so that one scene of a full-size study can be
measured and the rest extrapolated by frame count (docs/studies.md, "Speed"). --loop-seconds
shortens that scene's loop for the same purpose. Prints the build's own split (render, encode,
metrics), the wall and CPU time of the whole process tree (children included: ffmpeg, the
fractalization and metric threads) and the size on disk, as one JSON object.
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time


def trimmed(config_path, scenes, loop_seconds, tmp):
    base = os.path.dirname(os.path.abspath(config_path))
    config = json.load(open(config_path))
    keep = []
    for entry in config["scenes"]:
        name = entry.get("name") or json.load(open(os.path.join(base, entry["config"])))["name"]
        if name in scenes:
            entry = dict(entry, config=os.path.join(base, entry["config"]))
            if loop_seconds and not entry.get("still"):
                entry["loop_seconds"] = loop_seconds
            keep.append((name, entry))
    if not keep:
        sys.exit(f"no scene of {config_path} is called {','.join(scenes)}")
    protocol = json.load(open(os.path.join(base, config["protocol"])))
    methods = [m if isinstance(m, str) else m["name"] for m in config["methods"]]
    ids = {f"{name}-{m}" for name, _ in keep for m in methods}
    tasks = [t for t in protocol["tasks"] if "items" not in t or set(t["items"]) <= ids]
    task_ids = {t["id"] for t in tasks}
    protocol["tasks"] = tasks
    protocol["conditions"] = [
        {"id": c["id"], "tasks": [t for t in c["tasks"] if t in task_ids]}
        for c in protocol["conditions"][:1]
    ]
    json.dump(protocol, open(os.path.join(tmp, "protocol.json"), "w"))
    config["protocol"] = "protocol.json"
    config["scenes"] = [entry for _, entry in keep]
    path = os.path.join(tmp, "study.json")
    json.dump(config, open(path, "w"))
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("config")
    ap.add_argument("--scenes")
    ap.add_argument("--loop-seconds", type=float)
    ap.add_argument("--preview", type=float, default=1.0)
    ap.add_argument("--percept", default="build/release/cli/percept")
    ap.add_argument("--keep", help="output folder (default: a temporary one, removed)")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="percept-study-bench-") as tmp:
        config = a.config
        if a.scenes:
            config = trimmed(a.config, a.scenes.split(","), a.loop_seconds, tmp)
        out = a.keep or os.path.join(tmp, "out")
        start = time.monotonic()
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        r = subprocess.run([a.percept, "study", "build", config, "--out", out, "--preview",
                            str(a.preview), "--force", "--json", "--quiet"],
                           capture_output=True, text=True)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        if r.returncode != 0:
            sys.exit(r.stderr)
        result = json.loads(r.stdout)
        result["wall_seconds"] = time.monotonic() - start
        result["cpu_seconds"] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        result["load_average"] = os.getloadavg()
        result["frames"] = sum(s["frames"] for s in result.get("scenes", []))
        print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
