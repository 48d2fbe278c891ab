#!/usr/bin/env python3
"""Draw a case's map with its ground truth and, optionally, estimated trajectories.

Usage: plot_case.py CASE_DIR OUT.png [--estimate LABEL=EST.tum ...] [--title TEXT]
                    [--errors ERRORS.png [--status STATUS.csv]]

--errors also draws the position error of each estimate over time (each estimate paired
with the ground-truth pose nearest in time, within 0.02 s, as `bioloc evaluate` pairs them),
with the case's kidnaps marked. --status (the file `bioloc localize --status` writes for
the first estimate) shades that figure's background by what the localizer said: tracking,
ambiguous, lost or initializing (docs/EVALUATION.md).

Reads the ROS map and TUM trajectories through the Python module bioloc; needs matplotlib
(Debian: python3-matplotlib).
"""
import argparse
import csv
import io
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402


# bioloc compare reads these exit codes as "matplotlib is missing" and "the module is".
EXIT_NO_MATPLOTLIB = 3
EXIT_NO_MODULE = 4


def save_figure(bioloc, fig, path, dpi=90, tight=True):
    """Writes the figure through bioloc's output module, whole or not at all and never over
    a device, a FIFO or a directory, in the format its extension names (PNG without one).
    tight: crop to the drawn area (bbox_inches="tight")."""
    buffer = io.BytesIO()
    extension = os.path.splitext(str(path))[1][1:].lower()
    fig.savefig(buffer, format=extension or "png", dpi=dpi,
                bbox_inches="tight" if tight else None)
    bioloc.write_file(path, buffer.getvalue())


def load_bioloc():
    """The Python module bioloc: on PYTHONPATH (bioloc compare sets it), else the build tree
    beside these scripts (build/python, after building the target bioloc_python)."""
    try:
        import bioloc
    except ImportError:
        here = os.path.dirname(os.path.abspath(__file__))
        sys.path.insert(0, os.path.join(here, os.pardir, "build", "python"))
        try:
            import bioloc
        except ImportError:
            print("%s: needs the Python module bioloc (build the target bioloc_python, or "
                  "set PYTHONPATH to <build>/python)" % os.path.basename(sys.argv[0]),
                  file=sys.stderr)
            sys.exit(EXIT_NO_MODULE)
    return bioloc


def map_image(bioloc, case):
    """A case's map as (pixels, extent): the PGM's grey values, row 0 at the top, and the
    [x_min, x_max, y_min, y_max] it covers in metres, for matplotlib's imshow."""
    m = bioloc.Map.load(os.path.join(case, "map.yaml"))
    rows, cols = m.shape
    x0, y0 = m.origin
    return m.occupancy, [x0, x0 + cols * m.resolution, y0, y0 + rows * m.resolution]


# Bad input (a status file that does not parse), as the bioloc CLI exits on it.
EXIT_BAD_INPUT = 2

STATUS_HEADER = ["stamp", "status", "confidence", "cov_xx", "cov_xy", "cov_yy", "cov_yawyaw",
                 "hypotheses"]
# Background of the error figure per status: calm for tracking, warm for the doubts.
STATUS_COLORS = {
    "tracking": "#d8f0d8",
    "ambiguous": "#fde9a9",
    "lost": "#f6c1c1",
    "initializing": "#dddddd",
}
# The evaluator's association tolerance (docs/EVALUATION.md, "Association").
ASSOCIATION_TOLERANCE = 0.02


class BadInput(Exception):
    """A file that does not parse: the message is `file:line: what`."""


def read_status(path):
    """(stamps, statuses) of a status file, checked line by line (header, field count,
    stamp, status name, stamp order); the C++ reader checks every other field."""
    stamps, statuses = [], []
    with open(path, newline="") as f:
        rows = csv.reader(f)
        header = next(rows, None)
        if header is None or [h.strip() for h in header] != STATUS_HEADER:
            raise BadInput("%s:1: header must be %s" % (path, ",".join(STATUS_HEADER)))
        for row in rows:
            line = rows.line_num
            if len(row) != len(STATUS_HEADER):
                raise BadInput("%s:%d: has %d fields, expected %d" %
                               (path, line, len(row), len(STATUS_HEADER)))
            try:
                stamp = float(row[0])
            except ValueError:
                raise BadInput("%s:%d: stamp is not a number: %r" % (path, line, row[0]))
            if stamp != stamp or stamp in (float("inf"), float("-inf")):
                raise BadInput("%s:%d: stamp is not finite" % (path, line))
            if stamps and stamp < stamps[-1]:
                raise BadInput("%s:%d: stamp is lower than the previous row's" % (path, line))
            status = row[1].strip()
            if status not in STATUS_COLORS:
                raise BadInput("%s:%d: status %r is not one of %s" %
                               (path, line, status, ", ".join(STATUS_COLORS)))
            stamps.append(stamp)
            statuses.append(status)
    return stamps, statuses


def status_spans(stamps, statuses):
    """Runs of one status as (status, t_begin, t_end): each run lasts until the next run
    starts; the last one until the last stamp."""
    spans = []
    for stamp, status in zip(stamps, statuses):
        if spans and spans[-1][0] == status:
            continue
        if spans:
            spans[-1][2] = stamp
        spans.append([status, stamp, stamp])
    if spans:
        spans[-1][2] = stamps[-1]
    return [tuple(s) for s in spans]


def position_errors(estimate, truth):
    """(stamps, errors in m) of the estimates that have a ground-truth pose within the
    association tolerance, paired with the nearest one in time."""
    ts = np.asarray(truth["stamp"])
    out_t, out_e = [], []
    if len(ts) == 0:
        return out_t, out_e
    for stamp, x, y in zip(estimate["stamp"], estimate["x"], estimate["y"]):
        j = int(np.searchsorted(ts, stamp))
        candidates = [k for k in (j - 1, j) if 0 <= k < len(ts)]
        k = min(candidates, key=lambda c: abs(ts[c] - stamp))
        if abs(ts[k] - stamp) <= ASSOCIATION_TOLERANCE:
            out_t.append(stamp)
            out_e.append(float(np.hypot(x - truth["x"][k], y - truth["y"][k])))
    return out_t, out_e


def shade_status(ax, stamps, statuses, t0):
    """Shades ax's background by status, with one legend entry per status shown."""
    shown = []
    for status, begin, end in status_spans(stamps, statuses):
        ax.axvspan(begin - t0, end - t0, color=STATUS_COLORS[status], lw=0, zorder=0)
        if status not in shown:
            shown.append(status)
    return [Patch(color=STATUS_COLORS[s], label=s) for s in STATUS_COLORS if s in shown]


def draw_errors(bioloc, args, truth, status, output):
    """The position error of each estimate over time, kidnaps marked, the background
    shaded by status ((stamps, statuses) of read_status, or None)."""
    t0 = truth["stamp"][0] if len(truth["stamp"]) else 0.0
    fig, ax = plt.subplots(figsize=(10, 3.5))
    handles = []
    if status is not None:
        handles += shade_status(ax, status[0], status[1], t0)
    for spec in args.estimate:
        label, _, path = spec.partition("=")
        t, d = position_errors(bioloc.read_tum(path), truth)
        line, = ax.plot([s - t0 for s in t], d, lw=0.7, label=label)
        handles.append(line)
    meta_path = os.path.join(args.case, "meta.json")
    if os.path.exists(meta_path):
        with open(meta_path) as f:
            for k in json.load(f).get("kidnaps", []):
                ax.axvline(k - t0, color="k", ls="--", lw=0.8)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("position error [m]")
    ax.set_yscale("log")
    ax.set_title("Localization error" + (" (background: status)" if status is not None else ""))
    ax.legend(handles=handles, fontsize=8, loc="upper right")
    save_figure(bioloc, fig, output)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case")
    parser.add_argument("output")
    parser.add_argument("--estimate", action="append", default=[], metavar="LABEL=FILE")
    parser.add_argument("--title", default=None)
    parser.add_argument("--errors", default=None, metavar="ERRORS.png",
                        help="also draw each estimate's position error over time")
    parser.add_argument("--status", default=None, metavar="STATUS.csv",
                        help="shade the error figure by the first estimate's status")
    args = parser.parse_args()
    if args.errors and not args.estimate:
        parser.error("--errors needs at least one --estimate")
    if args.status and not args.errors:
        parser.error("--status shades the error figure: give --errors too")
    status = None
    if args.status:
        try:
            status = read_status(args.status)
        except BadInput as e:
            print("%s: %s" % (os.path.basename(sys.argv[0]), e), file=sys.stderr)
            sys.exit(EXIT_BAD_INPUT)

    bioloc = load_bioloc()
    pixels, extent = map_image(bioloc, args.case)
    aspect = (extent[3] - extent[2]) / max(extent[1] - extent[0], 1e-9)
    fig, ax = plt.subplots(figsize=(10, max(3.0, 10 * aspect)))
    ax.imshow(pixels, cmap="gray", vmin=0, vmax=255, extent=extent, interpolation="nearest")
    truth = bioloc.read_tum(os.path.join(args.case, "groundtruth.tum"))
    gx, gy = truth["x"], truth["y"]
    ax.plot(gx, gy, color="tab:red", lw=0.8, label="ground truth")
    ax.plot(gx[:1], gy[:1], "o", color="gold", ms=7, label="start")
    ax.plot(gx[-1:], gy[-1:], "s", color="tab:red", ms=6, label="end")
    for spec in args.estimate:
        label, _, path = spec.partition("=")
        estimate = bioloc.read_tum(path)
        ax.plot(estimate["x"], estimate["y"], lw=0.7, label=label)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(args.title or os.path.basename(os.path.normpath(args.case)))
    ax.legend(loc="best", fontsize=8)
    save_figure(bioloc, fig, args.output)
    plt.close(fig)
    if args.errors:
        draw_errors(bioloc, args, truth, status, args.errors)


if __name__ == "__main__":
    try:
        main()
    except ValueError as e:
        if not type(e).__module__.startswith("bioloc"):
            raise
        # bioloc.InputError or ConfigError: a bad file or a refused output path.
        print("%s: %s" % (os.path.basename(sys.argv[0]), e), file=sys.stderr)
        sys.exit(EXIT_BAD_INPUT)
