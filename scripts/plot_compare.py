#!/usr/bin/env python3
"""Figures of a `bioloc compare` study, after the paper's Figs. 1-5.

Usage: plot_compare.py RESULTS_DIR   (the --output directory of bioloc compare)

Writes into RESULTS_DIR:
  trajectories.png  map, ground truth and each method's first run (Fig. 1)
  errors.png        position error over time, one panel per method (Figs. 2-3), its
                    background shaded by what the method said (tracking, ambiguous,
                    lost, initializing) where compare wrote its status file
  convergence.png   the first minute on a log scale, for global cases (Fig. 4)
  kidnap.png        x, y and error over time with the kidnap times marked, and
                    view-cell injection events where a run logged them (Fig. 5)
Needs matplotlib (Debian: python3-matplotlib) and the Python module bioloc, which reads
the map and trajectories.
"""
import csv
import json
import os
import sys

try:
    import matplotlib
except ImportError:
    # bioloc compare reads exit code 3 as "matplotlib is missing".
    print("plot_compare.py: needs matplotlib (Debian: python3-matplotlib)", file=sys.stderr)
    sys.exit(3)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_case import (BadInput, load_bioloc, map_image, read_status, save_figure,  # noqa: E402
                       shade_status)

bioloc = load_bioloc()

COLORS = {"posecell": "tab:blue", "mcl": "tab:orange"}


def read_errors(path):
    t, d = [], []
    with open(path) as f:
        for row in csv.DictReader(f):
            t.append(float(row["stamp"]))
            d.append(float(row["dist"]))
    return t, d


def read_tum_full(path):
    """(stamps, xs, ys) of a TUM file."""
    t = bioloc.read_tum(path)
    return t["stamp"], t["x"], t["y"]


def draw_errors(out, results, first, meta, t0):
    methods = list(first)
    fig, axes = plt.subplots(len(methods), 1, figsize=(10, 1.0 + 2.5 * len(methods)),
                             sharex=True, squeeze=False)
    for ax, m in zip(axes[:, 0], methods):
        stem = first[m]["estimate"][:-len(".tum")]
        t, d = read_errors(os.path.join(out, stem + "-errors.csv"))
        mean = results["methods"][m]["mean_whole_run"]["mean_dist"]
        line, = ax.plot([s - t0 for s in t], d, lw=0.7, color=COLORS.get(m),
                        label="%s (mean %.3f m)" % (m, mean))
        handles = [line]
        status_file = os.path.join(out, stem + "-status.csv")
        if os.path.exists(status_file):
            stamps, statuses = read_status(status_file)
            handles += shade_status(ax, stamps, statuses, t0)
        for k in meta.get("kidnaps", []):
            ax.axvline(k - t0, color="k", ls="--", lw=0.8)
        ax.set_ylabel("position error [m]")
        ax.set_yscale("log")
        ax.legend(handles=handles, fontsize=8, loc="upper right")
    axes[-1, 0].set_xlabel("time [s]")
    axes[0, 0].set_title("Localization error, shaded by the reported status")
    save_figure(bioloc, fig, os.path.join(out, "errors.png"))
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    results = json.load(open(os.path.join(out, "results.json")))
    case = results["case"]
    meta = json.load(open(os.path.join(case, "meta.json")))
    methods = list(results["methods"].keys())
    first = {m: results["methods"][m]["runs"][0] for m in methods}
    t0 = read_tum_full(os.path.join(case, "groundtruth.tum"))[0][0]

    # Fig. 1: the map with the true and estimated trajectories.
    pixels, extent = map_image(bioloc, case)
    aspect = (extent[3] - extent[2]) / max(extent[1] - extent[0], 1e-9)
    fig, ax = plt.subplots(figsize=(10, max(3.0, 10 * aspect)))
    ax.imshow(pixels, cmap="gray", vmin=0, vmax=255, extent=extent, interpolation="nearest")
    _, gx, gy = read_tum_full(os.path.join(case, "groundtruth.tum"))
    ax.plot(gx, gy, color="tab:red", lw=1.0, label="ground truth")
    ax.plot(gx[:1], gy[:1], "o", color="gold", ms=8, label="start")
    for m in methods:
        _, ex, ey = read_tum_full(os.path.join(out, first[m]["estimate"]))
        ax.plot(ex, ey, lw=0.7, color=COLORS.get(m), label=m)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("%s: trajectories" % os.path.basename(os.path.normpath(case)))
    ax.legend(fontsize=8)
    save_figure(bioloc, fig, os.path.join(out, "trajectories.png"))
    plt.close(fig)

    # Figs. 2-3: error over time, one panel per method shaded by its status.
    draw_errors(out, results, first, meta, t0)

    # Fig. 4: convergence without an initial estimate.
    if meta.get("scenario") == "global" or results.get("global"):
        fig, ax = plt.subplots(figsize=(8, 3.5))
        for m in methods:
            stem = first[m]["estimate"][:-len(".tum")]
            t, d = read_errors(os.path.join(out, stem + "-errors.csv"))
            conv = first[m]["convergence"]["time_to_converge_s"]
            label = m + (" (converged after %.1f s)" % conv if conv is not None else " (never)")
            pts = [(s - t0, e) for s, e in zip(t, d) if s - t0 <= 60.0]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], color=COLORS.get(m), label=label)
        ax.axhline(0.2, color="gray", ls=":", lw=0.8)
        ax.set_yscale("log")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("position error [m]")
        ax.set_title("Global localization without an initial estimate")
        ax.legend(fontsize=8)
        save_figure(bioloc, fig, os.path.join(out, "convergence.png"))
        plt.close(fig)

    # Fig. 5: kidnapping recovery.
    if meta.get("kidnaps"):
        fig, axes = plt.subplots(3, 1, figsize=(10, 7), sharex=True)
        tt, tx, ty = read_tum_full(os.path.join(case, "groundtruth.tum"))
        axes[0].plot([s - t0 for s in tt], tx, "k-", lw=1.0, label="truth")
        axes[1].plot([s - t0 for s in tt], ty, "k-", lw=1.0, label="truth")
        for m in methods:
            et, ex, ey = read_tum_full(os.path.join(out, first[m]["estimate"]))
            axes[0].plot([s - t0 for s in et], ex, lw=0.7, color=COLORS.get(m), label=m)
            axes[1].plot([s - t0 for s in et], ey, lw=0.7, color=COLORS.get(m), label=m)
            stem = first[m]["estimate"][:-len(".tum")]
            t, d = read_errors(os.path.join(out, stem + "-errors.csv"))
            axes[2].plot([s - t0 for s in t], d, lw=0.7, color=COLORS.get(m), label=m)
            events = os.path.join(out, stem + "-events.csv")
            if os.path.exists(events):
                with open(events) as f:
                    stamps = [float(row["stamp"]) - t0 for row in csv.DictReader(f)]
                if stamps:
                    # The paper's "landmark curve": when the view cells injected activity.
                    axes[2].plot(stamps, [0.97] * len(stamps), "v", ms=5, color=COLORS.get(m),
                                 transform=axes[2].get_xaxis_transform(), ls="none",
                                 label="%s view-cell injections (%d)" % (m, len(stamps)))
        for k in meta["kidnaps"]:
            for a in axes:
                a.axvline(k - t0, color="r", ls="--", lw=0.8)
        axes[0].set_ylabel("x [m]")
        axes[1].set_ylabel("y [m]")
        axes[2].set_ylabel("error [m]")
        axes[2].set_yscale("log")
        axes[2].set_xlabel("time [s]")
        axes[0].legend(fontsize=8)
        axes[2].legend(fontsize=8, loc="center right")
        axes[0].set_title("Recovery from kidnapping (red: kidnaps)")
        save_figure(bioloc, fig, os.path.join(out, "kidnap.png"))
        plt.close(fig)


if __name__ == "__main__":
    try:
        main()
    except (BadInput, bioloc.InputError) as e:  # a bad file, or an output path refused
        print("plot_compare.py: %s" % e, file=sys.stderr)
        sys.exit(2)
