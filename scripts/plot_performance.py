#!/usr/bin/python3
"""Scaling plots for docs/PERFORMANCE.md from Google Benchmark JSON output.

Reads the JSON files written by the commands in docs/PERFORMANCE.md:
  bench_posecell --benchmark_out=DIR/posecell.json --benchmark_out_format=json ...
  bench_roofline, bench_mcl, bench_likelihood_grid likewise (roofline.json, mcl.json,
  likelihood_grid.json). Missing files are skipped. Medians are used when the runs were
  repeated (aggregate "median"), else the single run.

Usage: /usr/bin/python3 scripts/plot_performance.py DIR [OUT_DIR=docs/img]
(matplotlib is installed for /usr/bin/python3.)
"""
import json
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_case import load_bioloc, save_figure  # noqa: E402  (bioloc's output module)

BIOLOC = load_bioloc()

UNIT_MS = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}


def load(path):
    """{run_name: milliseconds}, medians preferred."""
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        data = json.load(f)
    single, median = {}, {}
    for b in data.get("benchmarks", []):
        if b.get("error_occurred"):
            continue
        name = b.get("run_name", b["name"])
        ms = b["real_time"] * UNIT_MS[b.get("time_unit", "ns")]
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                median[name] = (ms, b)
        else:
            single.setdefault(name, (ms, b))
    single.update(median)
    return single


def parts(name):
    """'BM_Scaled/full/1000/90/1/iterations:2/manual_time' -> ['BM_Scaled','full','1000',...]"""
    return [p for p in name.split("/") if ":" not in p and p not in ("manual_time", "real_time")]


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.tight_layout()
    save_figure(BIOLOC, fig, path, dpi=110, tight=False)
    plt.close(fig)
    print("wrote", path)


def draw(ax, pts, label, style="-o"):
    """One log-log line through (x, y) points, in x order."""
    pts.sort()
    ax.loglog([x for x, _ in pts], [y for _, y in pts], style, label=label, markersize=4)


def finish(ax, xlabel, ylabel=None, title=None, legend_size=8):
    """The labels, grid and legend every panel shares (None leaves one out)."""
    ax.set_xlabel(xlabel)
    if ylabel is not None:
        ax.set_ylabel(ylabel)
    if title is not None:
        ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    if legend_size is not None:
        ax.legend(fontsize=legend_size)


def plot_posecell_scaling(runs, roofline, out_dir):
    series = defaultdict(list)  # (stage, threads) -> [(cells, ms)]
    for name, (ms, _) in runs.items():
        p = parts(name)
        if p[0] != "BM_Scaled":
            continue
        stage, cells, threads = p[1], int(p[2]), int(p[4])
        series[(stage, threads)].append((cells, ms))
    for name, (ms, _) in roofline.items():
        p = parts(name)
        if p[0] == "BM_RooflineScaled" and p[4] == "0":
            series[("gather roofline", int(p[3]))].append((int(p[1]), ms))
    if not series:
        return
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for ax, threads in zip(axes, (1, 2)):
        for (stage, t), pts in sorted(series.items()):
            if t == threads:
                draw(ax, pts, stage, "k--" if stage == "gather roofline" else "-o")
        ax.axhline(100, color="grey", lw=0.8, ls=":", label="100 ms (global target)")
        finish(ax, "active cells",
               title=f"pose-cell stages, {threads} thread{'s' if threads > 1 else ''}, 90 beams",
               legend_size=None)
    axes[0].set_ylabel("ms per call (median wall time)")
    axes[1].legend(fontsize=8)
    save(fig, out_dir, "perf-posecell-scaling.png")

    speed = []
    one = {c: m for c, m in series.get(("full", 1), [])}
    for c, m in sorted(series.get(("full", 2), [])):
        if c in one:
            speed.append((c, one[c] / m))
    if speed:
        fig, ax = plt.subplots(figsize=(5.5, 4))
        ax.semilogx([c for c, _ in speed], [s for _, s in speed], "-o")
        ax.axhline(1.7, color="grey", ls=":", label="target 1.7x")
        ax.set_ylim(0, 2.2)
        finish(ax, "active cells", "full step: 1-thread / 2-thread time", legend_size="medium")
        save(fig, out_dir, "perf-speedup.png")


def single_thread_beams(source, prefix, select):
    """[(beams, µs)] of the 1-thread runs of `prefix`; select(parts) gives (beams, threads),
    or None to skip the run."""
    pts = []
    for name, (ms, _) in source.items():
        p = parts(name)
        if p[0] != prefix:
            continue
        picked = select(p)
        if picked is not None and picked[1] == 1:
            pts.append((picked[0], ms * 1e3))
    return pts


def tracking_stage(stage):
    """BM_Tracking/<stage>/<beams>/<threads>."""
    return lambda p: (int(p[2]), int(p[3])) if p[1] == stage else None


def coherent_roofline(p):
    """BM_RooflineTracking/<beams>/<threads>/<0 = coherent>."""
    return (int(p[1]), int(p[2])) if p[3] == "0" else None


def plot_beams(runs, roofline, out_dir):
    fig, ax = plt.subplots(figsize=(6, 4.2))
    drawn = False
    for label, source, prefix, select in (
            ("observe, tracking packet", runs, "BM_Tracking", tracking_stage("observe")),
            ("full step, tracking packet", runs, "BM_Tracking", tracking_stage("full")),
            ("gather roofline (coherent)", roofline, "BM_RooflineTracking", coherent_roofline)):
        pts = single_thread_beams(source, prefix, select)
        if pts:
            draw(ax, pts, label)
            drawn = True
    if not drawn:
        plt.close(fig)
        return
    ax.axhline(100, color="grey", lw=0.8, ls=":", label="0.1 ms target")
    finish(ax, "beams", "µs (median, 1 thread)", "tracking (1 017 cells) by beams")
    save(fig, out_dir, "perf-beams.png")


def plot_stages(runs, prefix, out_dir, name, xlabel, ylabel, title):
    """One line per benchmark <prefix><stage>/<size>: ms against size."""
    series = defaultdict(list)
    for run_name, (ms, _) in runs.items():
        p = parts(run_name)
        if len(p) >= 2 and p[0].startswith(prefix):
            series[p[0][len(prefix):]].append((int(p[1]), ms))
    if not series:
        return
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for stage, pts in sorted(series.items()):
        draw(ax, pts, stage)
    finish(ax, xlabel, ylabel, title)
    save(fig, out_dir, name)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    src = sys.argv[1]
    out_dir = sys.argv[2] if len(sys.argv) > 2 else "docs/img"
    os.makedirs(out_dir, exist_ok=True)
    posecell = load(os.path.join(src, "posecell.json"))
    roofline = load(os.path.join(src, "roofline.json"))
    plot_posecell_scaling(posecell, roofline, out_dir)
    plot_beams(posecell, roofline, out_dir)
    plot_stages(load(os.path.join(src, "mcl.json")), "mcl", out_dir, "perf-mcl-scaling.png",
                "particles", "ms per call (median)", "MCL stages (20 m room, 60 of 360 beams)")
    plot_stages(load(os.path.join(src, "likelihood_grid.json")), "BM_", out_dir,
                "perf-likelihood-grid.png", "map side (m), square, 0.05 m cells", "ms (median)",
                "likelihood-grid precompute")


if __name__ == "__main__":
    main()
