#!/usr/bin/python3
"""Cost of localization against the map's free area, log-log, from measure_scaling.py's CSV.

Usage: /usr/bin/python3 scripts/plot_scaling.py SCALING.csv OUT.png

Four panels: wall time of the whole run, setup time, ms per update and peak RSS, each with
one line per method and start (MCL global: the run with the fewest particles that
converged). A run killed at a limit is drawn as an open marker at the value it had reached
when killed (its wall time and RSS), a skipped one not at all. Needs matplotlib (Debian:
python3-matplotlib).
"""
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_case import load_bioloc, save_figure  # noqa: E402  (bioloc's output module)

PANELS = [("wall_s", "wall time of the run [s]"), ("setup_s", "setup [s]"),
          ("ms_per_update", "per update [ms]"), ("peak_rss_mb", "peak RSS [MB]")]


def series_of(rows):
    """{label: {area: row}}: per method and start the run that stands for the area."""
    series = defaultdict(dict)
    for r in rows:
        if not r["wall_s"]:
            continue  # a skip or a summary line
        label = f"{r['method']} {r['start']}"
        area = float(r["free_area_m2"])
        if r["method"] == "mcl" and r["start"] == "global":
            label += " (fewest particles that converged)"
            if r["converged"] != "true" and not r["status"].startswith("killed"):
                continue
            if area in series[label] and series[label][area]["converged"] == "true":
                continue  # the first converged count is the one needed
        series[label][area] = r
    return series


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[0], newline="") as f:
        rows = list(csv.DictReader(f))
    series = series_of(rows)
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    for ax, (key, title) in zip(axes.flat, PANELS):
        for label, by_area in sorted(series.items()):
            done = [(a, float(r[key])) for a, r in sorted(by_area.items())
                    if r["status"] == "ok" and r[key]]
            killed = [(a, float(r[key])) for a, r in sorted(by_area.items())
                      if r["status"].startswith("killed") and r[key]]
            line = None
            if done:
                (line,) = ax.plot(*zip(*done), "-o", label=label)
            if killed:
                ax.plot(*zip(*killed), "o", mfc="none",
                        color=line.get_color() if line else None,
                        label=None if line else label + " (killed at a limit)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("free area [m²]")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
    axes.flat[0].legend(fontsize=8)
    fig.suptitle("Localization cost against free area (campus, open marker: killed at a limit)")
    fig.tight_layout()
    save_figure(load_bioloc(), fig, argv[1], dpi=110, tight=False)
    print("wrote", argv[1])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
