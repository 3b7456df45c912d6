"""Writes OUT/region_study.html from OUT/region_study.json (region_study.py): the per-task
Kendall tau table, each measure's ordering next to the thesis's, and links to the per-scene
reports with the plots over time (OUT/measures/<scene>_<style>/report.html).

usage: /usr/bin/python3 bench/temporal/tau_report.py OUT
"""
import html
import json
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import thesis_orderings  # noqa: E402


def main():
    out = pathlib.Path(sys.argv[1])
    rows = json.loads((out / "region_study.json").read_text())
    cells = []
    for r in rows:
        vals = sorted((v, m) for m, v in r["values"].items() if v is not None)
        order = " < ".join(f"{thesis_orderings.SHORT[m]} {v:.3g}" for v, m in vals)
        tau = "–" if r["tau"] is None else f"{r['tau']:.3f}"
        p = "–" if r["p"] is None else f"{r['p']:.3f}"
        cells.append(f"<tr><td>{html.escape(r['task'])}</td><td>{r['measure']}</td>"
                     f"<td>{r['style']}</td><td>{html.escape(order)}</td>"
                     f"<td>{html.escape(thesis_orderings.describe(r['thesis_ranks']))}</td>"
                     f"<td>{tau}</td><td>{p}</td></tr>")
    links = "".join(f"<li><a href='{d.relative_to(out)}/report.html'>{d.name}</a></li>"
                    for d in sorted((out / "measures").iterdir()) if (d / "report.html").exists())
    (out / "region_study.html").write_text(
        "<!doctype html><html><head><meta charset='utf-8'><title>Temporal measures vs the "
        "thesis study</title><style>body{font-family:sans-serif;margin:2em}td,th{padding:2px "
        "8px}th{background:#eee}</style></head><body><h1>Objective measures against the "
        "participants' orderings (thesis ch. 11)</h1><p>Lower is better for every measure; "
        "thesis orderings from the text (bench/temporal/thesis_orderings.py); Kendall's τ-b "
        "from <code>percept stats kendall-tau</code>.</p><table><tr><th>task</th><th>measure"
        "</th><th>style</th><th>measure's order</th><th>thesis order</th><th>τ</th><th>p</th>"
        "</tr>" + "".join(cells) + "</table><h2>Plots over time</h2><ul>" + links +
        "</ul></body></html>\n")


if __name__ == "__main__":
    main()
