#!/usr/bin/env python3
"""Draw a case's map with its ground truth and, optionally, estimated trajectories.

Usage: plot_case.py CASE_DIR OUT.png [--estimate LABEL=EST.tum ...] [--title TEXT]

Reads the ROS map and TUM trajectories through the Python module bioloc; needs matplotlib
(Debian: python3-matplotlib).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


# bioloc compare reads these exit codes as "matplotlib is missing" and "the module is".
EXIT_NO_MATPLOTLIB = 3
EXIT_NO_MODULE = 4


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


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case")
    parser.add_argument("output")
    parser.add_argument("--estimate", action="append", default=[], metavar="LABEL=FILE")
    parser.add_argument("--title", default=None)
    args = parser.parse_args()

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
    fig.savefig(args.output, dpi=90, bbox_inches="tight")


if __name__ == "__main__":
    main()
