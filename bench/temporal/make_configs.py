"""Measurement configs for the region-methods study (thesis ch. 11): the chapter-11 scenes of
stimuli_configs/ with the six methods, once in the `raw` style (the pattern before the colour
map, with the exact buffers) and once in the final style, at a modest resolution.

usage: make_configs.py OUT_DIR [--width 320] [--height 240]
"""
import argparse
import json
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
METHODS = ["shower_door", "texture_mapping", "dynamic_2d", "advection", "solid_texture",
           "npr_gabor"]
# Simple stimuli: black-and-white hatching = binary threshold of the pattern (§11.2); complex:
# coloured cross hatching (§11.3, Fig. 11.5).
FINAL = {"sphere_plane": "threshold", "pitcher_translation": "threshold",
         "pitcher_rotation": "threshold", "pitcher_zoom": "threshold",
         "indoor": {"name": "cross_hatching", "color": True}}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("--width", type=int, default=320)
    parser.add_argument("--height", type=int, default=240)
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for scene, final in FINAL.items():
        base = json.loads((ROOT / "stimuli_configs" / f"{scene}.json").read_text())
        base["resolution"] = [args.width, args.height]
        for variant, style in (("raw", "raw"), ("final", final)):
            config = json.loads(json.dumps(base))
            config["name"] = f"{scene}_{variant}"
            config["methods"] = [{"name": m, "style": style} for m in METHODS]
            output = config.setdefault("output", {})
            output["exr_buffers"] = ["object_id"] + (["motion_next"] if base.get("duration") else [])
            output["video"] = {"mp4": False, "webm": False, "lossless": False}
            if variant == "raw":
                # Raw measures the pattern alone: no outlines drawn over it.
                config["outlines"] = {"enabled": False}
            (out / f"{scene}_{variant}.json").write_text(json.dumps(config, indent=1))
        # The 2D reference pattern: shower door (the tile in image pixels) on a plane that
        # fills the view, in each style.
        for variant, style in (("raw", "raw"), ("final", final)):
            ref = json.loads((ROOT / "stimuli_configs" / "sphere_plane.json").read_text())
            ref["name"] = f"reference_{scene}_{variant}"
            ref["resolution"] = [args.width, args.height]
            ref["objects"] = [ref["objects"][0]]
            ref["outlines"] = {"enabled": False}
            ref["methods"] = [{"name": "shower_door", "style": style}]
            ref["output"] = {"exr_buffers": ["object_id"]}
            (out / f"reference_{scene}_{variant}.json").write_text(json.dumps(ref, indent=1))


if __name__ == "__main__":
    main()
