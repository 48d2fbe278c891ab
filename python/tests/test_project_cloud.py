"""bioloc.project_cloud against `bioloc project-scan` on the same cloud and options."""

import csv
import json
import math
import subprocess

import numpy as np
import pytest

import bioloc


def room_cloud(seed):
    """Points on the walls, floor and ceiling of a 6 m x 4 m x 2.5 m room, sensor frame at
    1 m height, with a few NaN returns as an organized cloud has."""
    rng = np.random.default_rng(seed)
    n = 4000
    side = rng.integers(0, 4, n)
    u = rng.uniform(0.0, 1.0, n)
    x = np.where(side == 0, 4.0, np.where(side == 1, -2.0, -2.0 + 6.0 * u))
    y = np.where(side == 2, 2.0, np.where(side == 3, -2.0, -2.0 + 4.0 * u))
    z = rng.uniform(-1.0, 1.5, n)
    walls = np.stack([x, y, z], axis=1)
    floor = np.stack([rng.uniform(-2, 4, 500), rng.uniform(-2, 2, 500), np.full(500, -1.0)], axis=1)
    cloud = np.concatenate([walls, floor]).astype(np.float32)
    cloud[::97] = np.nan
    return cloud


def write_kitti(path, points):
    with_intensity = np.concatenate([points, np.zeros((len(points), 1), np.float32)], axis=1)
    path.write_bytes(with_intensity.astype("<f4").tobytes())


def cli_ranges(cli, cloud_path, out_path, args):
    subprocess.run([cli, "project-scan", str(cloud_path), "--output", str(out_path), *args],
                   check=True, capture_output=True)
    with open(out_path, newline="") as f:
        return np.array([float(row["range"]) for row in csv.DictReader(f)], dtype=np.float32)


def test_matches_project_scan_bit_for_bit(cli, tmp_path):
    cloud = room_cloud(3)
    write_kitti(tmp_path / "cloud.bin", cloud)
    mount = (0.1, 0.0, 1.0, 0.0, 0.0, 0.3)
    expected = cli_ranges(cli, tmp_path / "cloud.bin", tmp_path / "scan.csv",
                          ["--z-min", "0.2", "--z-max", "1.8", "--beams", "180",
                           "--mount", *[str(v) for v in mount]])
    ranges = bioloc.project_cloud(cloud, z_min=0.2, z_max=1.8, beams=180, mount=mount)
    assert ranges.dtype == np.float32 and ranges.shape == (180,)
    assert np.isfinite(ranges).sum() > 150
    np.testing.assert_array_equal(ranges, expected)


def test_band_and_binning_are_the_projections(tmp_path):
    # One point per bearing bin, 2 m away, half of them above the band.
    beams = 8
    bearings = -math.pi + (np.arange(beams) + 0.5) * 2 * math.pi / beams
    z = np.where(np.arange(beams) % 2 == 0, 0.5, 3.0)
    cloud = np.stack([2 * np.cos(bearings), 2 * np.sin(bearings), z], axis=1)
    ranges = bioloc.project_cloud(cloud, z_min=0.0, z_max=1.0, beams=beams)
    np.testing.assert_allclose(ranges[0::2], 2.0, rtol=1e-6)
    assert np.isnan(ranges[1::2]).all()


def test_feeds_the_localizer(case_dir):
    # A cloud whose walls are the bundled map's, seen from the case's start, localizes there.
    m = bioloc.Map.load(case_dir / "map.yaml")
    occupancy = m.occupancy
    ys, xs = np.nonzero(occupancy == 0)  # the PGM's black: occupied
    res = m.resolution
    ox, oy = m.origin
    h = occupancy.shape[0]
    wx = ox + (xs + 0.5) * res
    wy = oy + (h - 1 - ys + 0.5) * res
    meta = json.loads((case_dir / "meta.json").read_text())
    px, py, pyaw = meta["initial_pose"]
    dx, dy = wx - px, wy - py
    local_x = math.cos(pyaw) * dx + math.sin(pyaw) * dy
    local_y = -math.sin(pyaw) * dx + math.cos(pyaw) * dy
    cloud = np.stack([local_x, local_y, np.full(len(wx), 0.5)], axis=1)
    ranges = bioloc.project_cloud(cloud, z_min=0.0, z_max=1.0, beams=360, range_max=8.0)
    loc = bioloc.Localizer(m, threads=1)
    loc.initialize(pose=(px, py, pyaw), sigma=(0.3, 0.2))
    inc = 2 * math.pi / 360
    e = loc.update((0.0, 0.0, 0.0), ranges, angle_min=-math.pi + inc / 2, angle_increment=inc,
                   range_max=8.0)
    assert math.hypot(e.pose[0] - px, e.pose[1] - py) < 0.1


def test_bad_options_raise_config_error():
    with pytest.raises(bioloc.ConfigError, match="height band"):
        bioloc.project_cloud(np.zeros((3, 3), np.float32), z_min=1.0, z_max=0.0)
    with pytest.raises(bioloc.ConfigError, match="N x 3"):
        bioloc.project_cloud(np.zeros((3, 2), np.float32), z_min=0.0, z_max=1.0)
