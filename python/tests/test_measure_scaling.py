"""scripts/measure_scaling.py and plot_scaling.py: the CSV of runs, the limits, the plot."""

import csv
import importlib.util
import pathlib
import subprocess
import sys

import pytest

SCRIPTS = pathlib.Path(__file__).resolve().parents[2] / "scripts"


def load(name):
    spec = importlib.util.spec_from_file_location(name, SCRIPTS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def measure(cli, out, *extra):
    subprocess.run([sys.executable, str(SCRIPTS / "measure_scaling.py"), str(out), "--bioloc",
                    cli, "--duration", "20", "--particles", "300,3000", *extra],
                   check=True, stdout=subprocess.DEVNULL)
    with open(out / "scaling.csv", newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def small_run(cli, tmp_path_factory):
    """One measurement on 100 and 200 m2: its directory and its rows."""
    out = tmp_path_factory.mktemp("scaling") / "out"
    return out, measure(cli, out, "--areas", "100,200")


def test_every_method_and_start_gets_a_row_per_area(small_run):
    out, rows = small_run
    for area in ("100.0", "200.0"):
        got = {(r["method"], r["start"]) for r in rows if r["free_area_m2"] == area}
        assert got == {("posecell", "tracking"), ("posecell", "global"), ("mcl", "tracking"),
                       ("mcl", "global")}
    tracking = [r for r in rows if r["start"] == "tracking"]
    assert all(r["status"] == "ok" and r["converged"] == "true" for r in tracking)
    for r in tracking:
        assert float(r["wall_s"]) > 0 and float(r["peak_rss_mb"]) > 1
        assert float(r["ms_per_update"]) > 0 and float(r["setup_s"]) >= 0
        assert r["scans"] == "101" and int(r["map_cells"]) > 10000
    commands = (out / "commands.txt").read_text().splitlines()
    assert sum(" localize " in c for c in commands) >= 8
    assert (out / "load.txt").read_text().startswith("before: ")


def test_a_run_over_the_memory_limit_is_killed_and_larger_areas_skipped(cli, tmp_path):
    # A global start on 100 m2 takes about 45 MB; tracking about 17 MB.
    rows = measure(cli, tmp_path / "out", "--areas", "100,200", "--max-rss-mb", "30")
    pc_global = [r for r in rows if r["method"] == "posecell" and r["start"] == "global"]
    assert pc_global[0]["status"] == "killed: RSS over 30 MB"
    assert pc_global[1]["status"] == "skipped: killed: RSS over 30 MB at 100 m2"
    assert not pc_global[1]["wall_s"]


def test_series_skips_what_would_need_twice_the_limit():
    series = load("measure_scaling").Series()
    series.record(1000.0, {"status": "ok", "peak_rss_mb": "300"})
    assert series.skip_reason(10000.0, 4000.0) is None  # 3 GB predicted: tried
    assert series.skip_reason(100000.0, 4000.0).startswith("skipped: 30000 MB predicted")


def test_plot_draws_the_csv(small_run, tmp_path):
    pytest.importorskip("matplotlib")
    png = tmp_path / "plot.png"
    subprocess.run([sys.executable, str(SCRIPTS / "plot_scaling.py"),
                    str(small_run[0] / "scaling.csv"), str(png)], check=True,
                   stdout=subprocess.DEVNULL)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
