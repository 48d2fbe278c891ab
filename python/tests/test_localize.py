"""localize_log and the streaming Localizer against `bioloc localize`."""

import math

import numpy as np
import pytest

import bioloc


def tum_lines(trajectory):
    """The poses as writeTum prints them (frontend/src/tum_io.cpp)."""
    return [
        "%.6f %.6f %.6f 0 0 0 %.9f %.9f" % (p["stamp"], p["x"], p["y"], math.sin(p["yaw"] / 2.0),
                                            math.cos(p["yaw"] / 2.0))
        for p in trajectory
    ]


def cli_lines(path):
    return [line for line in path.read_text().splitlines() if not line.startswith("#")]


@pytest.mark.parametrize("method", ["posecell", "mcl"])
def test_localize_log_matches_cli(method, cli_runs, python_runs):
    est = python_runs[method]
    assert est.dtype.names == ("stamp", "x", "y", "yaw")
    assert all(est.dtype[name] == np.float64 for name in est.dtype.names)
    assert len(est) > 1000
    assert np.all(np.diff(est["stamp"]) >= 0)
    assert tum_lines(est) == cli_lines(cli_runs[method])


def test_loadtxt_agrees(cli_runs, python_runs):
    cli = np.loadtxt(cli_runs["posecell"])
    est = python_runs["posecell"]
    np.testing.assert_array_equal(cli[:, 0], np.round(est["stamp"], 6))
    np.testing.assert_allclose(cli[:, 1], est["x"], atol=5e-7, rtol=0)
    np.testing.assert_allclose(cli[:, 2], est["y"], atol=5e-7, rtol=0)


def test_streaming_reproduces_localize_log(case_dir, meta, python_runs):
    m = bioloc.Map.load(case_dir / "map.yaml")
    loc = bioloc.Localizer(m, method="posecell", threads=1, seed=0,
                           landmarks=case_dir / "landmarks.txt")
    assert loc.gate == (0.0, 0.0)  # pose cells update on every scan by default
    loc.initialize(pose=tuple(meta["initial_pose"]), sigma=tuple(meta["initial_sigma"]))
    scans = bioloc.read_log(case_dir / "run.log")
    assert len(scans) == len(python_runs["posecell"])
    poses, previous = [], None
    for s in scans:
        motion = (0.0, 0.0, 0.0) if previous is None else bioloc.relative_motion(
            previous, s["odometry"])
        previous = s["odometry"]
        e = loc.update(motion=motion, ranges=s["ranges"], angle_min=s["angle_min"],
                       angle_increment=s["angle_increment"], range_max=s["range_max"],
                       range_min=s["range_min"], stamp=s["stamp"],
                       sensor_offset=s["sensor_offset"])
        poses.append(e.pose)
    assert isinstance(e, bioloc.Estimate)
    assert e.covariance.shape == (3, 3) and 0.0 <= e.confidence <= 1.0
    # Tracked from a known start on a case without a kidnap: it says so (docs/CONFIDENCE.md).
    assert e.status == "tracking" and e.hypothesis_count == 1
    assert 0.9 <= e.fit <= 1.0
    x, y, yaw, weight = e.hypotheses[0]
    assert (x, y, yaw) == e.pose and 0.0 < weight <= 1.0
    ref = python_runs["posecell"]
    np.testing.assert_array_equal(np.array(poses), np.stack([ref["x"], ref["y"], ref["yaw"]], 1))
    np.testing.assert_array_equal(np.array([s["stamp"] for s in scans]), ref["stamp"])


def test_read_log(case_dir):
    scans = bioloc.read_log(case_dir / "run.log")
    s = scans[0]
    assert s["type"] == "ROBOTLASER1"
    assert s["ranges"].dtype == np.float32 and s["ranges"].shape == (144,)
    assert s["range_max"] == pytest.approx(12.0)
    assert len(s["odometry"]) == 3


def test_config_dict_and_seed(case_dir, meta):
    m = bioloc.Map.load(case_dir / "map.yaml")
    gated = bioloc.Localizer(m, config={"posecell": {"update_min_d": 0.5}})
    assert gated.gate[0] == 0.5
    loc = bioloc.Localizer(m, method="mcl", threads=1, seed=3)
    loc.initialize_global()
    scan = bioloc.read_log(case_dir / "run.log")[0]
    e = loc.update((0.0, 0.0, 0.0), scan["ranges"], scan["angle_min"], scan["angle_increment"],
                   scan["range_max"])
    assert all(math.isfinite(v) for v in e.pose)
