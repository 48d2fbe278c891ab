#!/usr/bin/env python3
"""Draw a case's map with its ground truth and, optionally, estimated trajectories.

Usage: plot_case.py CASE_DIR OUT.png [--estimate LABEL=EST.tum ...] [--title TEXT]

Reads the ROS map (YAML + PGM) and TUM trajectories the bioloc tools write; needs only
Python 3 and matplotlib (Debian: python3-matplotlib).
"""
import argparse
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_map_yaml(path):
    text = open(path).read()
    def value(key):
        m = re.search(r"^%s:\s*(.+)$" % key, text, re.M)
        if not m:
            sys.exit("%s: missing key '%s'" % (path, key))
        return m.group(1).strip()
    image = value("image").strip("\"'")
    origin = [float(v) for v in value("origin").strip("[]").split(",")]
    return os.path.join(os.path.dirname(path), image), float(value("resolution")), origin


def read_pgm(path):
    data = open(path, "rb").read()
    tokens, pos = [], 0
    while len(tokens) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        tokens.append(data[start:pos])
    if tokens[0] != b"P5":
        sys.exit("%s: only binary PGM (P5) is drawn" % path)
    width, height = int(tokens[1]), int(tokens[2])
    pixels = data[pos + 1:pos + 1 + width * height]
    return [list(pixels[r * width:(r + 1) * width]) for r in range(height)], width, height


def read_tum(path):
    xs, ys = [], []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        f = line.split()
        xs.append(float(f[1]))
        ys.append(float(f[2]))
    return xs, ys


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case")
    parser.add_argument("output")
    parser.add_argument("--estimate", action="append", default=[], metavar="LABEL=FILE")
    parser.add_argument("--title", default=None)
    args = parser.parse_args()

    image, resolution, origin = read_map_yaml(os.path.join(args.case, "map.yaml"))
    pixels, width, height = read_pgm(image)
    extent = [origin[0], origin[0] + width * resolution, origin[1], origin[1] + height * resolution]
    aspect = (extent[3] - extent[2]) / max(extent[1] - extent[0], 1e-9)
    fig, ax = plt.subplots(figsize=(10, max(3.0, 10 * aspect)))
    ax.imshow(pixels, cmap="gray", vmin=0, vmax=255, extent=extent, interpolation="nearest")
    gx, gy = read_tum(os.path.join(args.case, "groundtruth.tum"))
    ax.plot(gx, gy, color="tab:red", lw=0.8, label="ground truth")
    ax.plot(gx[:1], gy[:1], "o", color="gold", ms=7, label="start")
    ax.plot(gx[-1:], gy[-1:], "s", color="tab:red", ms=6, label="end")
    for spec in args.estimate:
        label, _, path = spec.partition("=")
        ex, ey = read_tum(path)
        ax.plot(ex, ey, lw=0.7, label=label)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(args.title or os.path.basename(os.path.normpath(args.case)))
    ax.legend(loc="best", fontsize=8)
    fig.savefig(args.output, dpi=90, bbox_inches="tight")


if __name__ == "__main__":
    main()
