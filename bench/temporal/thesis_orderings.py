"""The participants' orderings of the six methods in the region-methods study (thesis ch. 11),
as the thesis text states them (the interval scales of Fig. 11.4 are a figure whose values are
not in the text; where the text groups methods as performing alike they share a mid-rank).
Rank 1 = best on the task's criterion: flattest, most coherent, least change.
Abbreviations: SD shower door, TM texture mapping, D2D dynamic 2D patterns, Adv bidirectional
advection, DST dynamic solid textures, nprGN NPR Gabor noise."""

SHORT = {"shower_door": "SD", "texture_mapping": "TM", "dynamic_2d": "D2D",
         "advection": "Adv", "solid_texture": "DST", "npr_gabor": "nprGN"}


def r(sd, tm, d2d, adv, dst, npr):
    return {"shower_door": sd, "texture_mapping": tm, "dynamic_2d": d2d, "advection": adv,
            "solid_texture": dst, "npr_gabor": npr}


TASKS = [
    # §11.2.1: "Shower Door and Dynamic 2D Patterns both produce perfectly flat images without
    # perspective distortion, while Dynamic Solid Textures and Texture Mapping both produce the
    # correct perspective. Of the hybrid 2D/3D methods, NPR Gabor noise seems slightly closer to
    # the 2D methods than Advection."
    {"name": "flatness, simple", "source": "§11.2.1", "scene": "sphere_plane",
     "ranks": r(1.5, 5.5, 1.5, 4, 5.5, 3),
     "measures": ["flat_ace", "flat_scale", "flat_anisotropy"]},
    # §11.2.2: "object space methods such as Texture Mapping and Dynamic Solid Textures are
    # significantly more coherent than the other techniques (p < 0.05), while Shower Door is
    # consistently the least coherent (p < 0.05). The three other approaches ... are perceived
    # almost equally. Depending on the motion ...: Advection performs better for rotation
    # (p < 0.05), whereas Dynamic 2D Patterns and NPR Gabor Noise perform better for the zoom."
    {"name": "coherent motion, translation", "source": "§11.2.2", "scene": "pitcher_translation",
     "ranks": r(6, 1.5, 4, 4, 1.5, 4), "measures": ["coherence", "coherence_normal"]},
    {"name": "coherent motion, rotation", "source": "§11.2.2", "scene": "pitcher_rotation",
     "ranks": r(6, 1.5, 4.5, 3, 1.5, 4.5), "measures": ["coherence", "coherence_normal"]},
    {"name": "coherent motion, zoom", "source": "§11.2.2", "scene": "pitcher_zoom",
     "ranks": r(6, 1.5, 3.5, 5, 1.5, 3.5), "measures": ["coherence", "coherence_normal"]},
    # §11.2.3: "Advection introduces the largest changes to the pattern ... swimming ... For
    # this kind of pattern, NPR Gabor Noise approach exhibits similar effects during rotations
    # and zoom." The others are not ordered by the text (tied).
    {"name": "temporal continuity, translation", "source": "§11.2.3",
     "scene": "pitcher_translation", "ranks": r(3, 3, 3, 6, 3, 3),
     "measures": ["residual", "continuous", "pops"]},
    {"name": "temporal continuity, rotation", "source": "§11.2.3", "scene": "pitcher_rotation",
     "ranks": r(2.5, 2.5, 2.5, 6, 2.5, 5), "measures": ["residual", "continuous", "pops"]},
    {"name": "temporal continuity, zoom", "source": "§11.2.3", "scene": "pitcher_zoom",
     "ranks": r(2.5, 2.5, 2.5, 6, 2.5, 5), "measures": ["residual", "continuous", "pops"]},
    # §11.3: "The responses concerning motion coherence are consistently in favor of object
    # space approaches. Our noise ranks with the best of the image space methods ... other
    # methods exhibit quite pronounced artifacts (e.g., swimming for Advection, static pattern
    # for Shower Door, high amount of sliding for D2D)."
    {"name": "coherent motion, complex (indoor)", "source": "§11.3", "scene": "indoor",
     "ranks": r(5, 1.5, 5, 5, 1.5, 3), "measures": ["coherence", "coherence_normal"]},
]


def describe(ranks):
    groups = {}
    for m, k in ranks.items():
        groups.setdefault(k, []).append(SHORT[m])
    return " < ".join("{" + ", ".join(g) + "}" if len(g) > 1 else g[0]
                      for _, g in sorted(groups.items()))
