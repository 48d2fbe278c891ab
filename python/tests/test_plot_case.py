"""scripts/plot_case.py: the map figure as before, and the error figure shaded by status."""

import importlib.util
import pathlib
import shutil
import subprocess
import sys

import pytest

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "scripts" / "plot_case.py"
HEADER = "stamp,status,confidence,cov_xx,cov_xy,cov_yy,cov_yawyaw,hypotheses\n"

matplotlib = pytest.importorskip("matplotlib")


def load_script():
    spec = importlib.util.spec_from_file_location("plot_case", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def plot_case():
    return load_script()


@pytest.fixture
def small_case(tmp_path, case_dir):
    """The bundled maze's map and ground truth, and an estimate 0.1 m off in x with a
    status file: initializing, tracking, lost, tracking."""
    case = tmp_path / "case"
    case.mkdir()
    for name in ("map.yaml", "map.pgm", "groundtruth.tum", "meta.json"):
        shutil.copy(case_dir / name, case / name)
    lines = [l for l in (case / "groundtruth.tum").read_text().splitlines()
             if l and not l.startswith("#")][:200]
    estimate = tmp_path / "est.tum"
    status = tmp_path / "status.csv"
    with open(estimate, "w") as est, open(status, "w") as st:
        st.write(HEADER)
        for i, line in enumerate(lines):
            f = line.split()
            f[1] = repr(float(f[1]) + 0.1)
            est.write(" ".join(f) + "\n")
            name = ("initializing" if i < 20 else "tracking" if i < 100 else
                    "lost" if i < 120 else "tracking")
            st.write("%s,%s,0.5,0.01,0,0.01,0.01,1\n" % (f[0], name))
    return case, estimate, status


def run(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)],
                          capture_output=True, text=True)


def test_status_spans_run_until_the_next_status_starts(plot_case):
    spans = plot_case.status_spans([0.0, 0.1, 0.2, 0.3, 0.4, 0.5],
                                   ["initializing", "tracking", "tracking", "lost", "lost",
                                    "tracking"])
    assert spans == [("initializing", 0.0, 0.1), ("tracking", 0.1, 0.3), ("lost", 0.3, 0.5),
                     ("tracking", 0.5, 0.5)]
    assert plot_case.status_spans([], []) == []


def test_shading_draws_one_band_per_run_and_one_legend_entry_per_status(plot_case):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    handles = plot_case.shade_status(ax, [10.0, 10.5, 11.0, 12.0],
                                     ["tracking", "ambiguous", "tracking", "tracking"], 10.0)
    assert len(ax.patches) == 2 + 1  # tracking, ambiguous, tracking
    assert [h.get_label() for h in handles] == ["tracking", "ambiguous"]
    first = ax.patches[0].get_xy()
    assert min(p[0] for p in first) == pytest.approx(0.0)
    assert max(p[0] for p in first) == pytest.approx(0.5)
    plt.close(fig)


def test_position_errors_pair_by_nearest_stamp_within_the_tolerance(plot_case):
    truth = {"stamp": [0.0, 1.0, 2.0], "x": [0.0, 1.0, 2.0], "y": [0.0, 0.0, 0.0]}
    estimate = {"stamp": [0.01, 1.5, 1.99], "x": [3.0, 1.0, 2.0], "y": [4.0, 0.0, 1.0]}
    t, e = plot_case.position_errors(estimate, truth)
    assert t == [0.01, 1.99]  # 1.5 is 0.5 s from any truth
    assert e == pytest.approx([5.0, 1.0])


def test_read_status_names_the_line_of_bad_input(plot_case, tmp_path):
    path = tmp_path / "s.csv"
    path.write_text(HEADER + "1,tracking,1,0,0,0,0,1\n2,sure,1,0,0,0,0,1\n")
    with pytest.raises(plot_case.BadInput, match=r"s\.csv:3: status 'sure'"):
        plot_case.read_status(path)
    path.write_text(HEADER + "2,tracking,1,0,0,0,0,1\n1,tracking,1,0,0,0,0,1\n")
    with pytest.raises(plot_case.BadInput, match=r"s\.csv:3: stamp is lower"):
        plot_case.read_status(path)
    path.write_text("stamp,x,y\n")
    with pytest.raises(plot_case.BadInput, match=r"s\.csv:1: header"):
        plot_case.read_status(path)


def test_the_script_draws_both_figures_with_and_without_status(small_case, tmp_path):
    case, estimate, status = small_case
    r = run(case, tmp_path / "map.png")  # the map alone, as before
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "map.png").stat().st_size > 0
    r = run(case, tmp_path / "map2.png", "--estimate", "est=%s" % estimate, "--errors",
            tmp_path / "errors.png")
    assert r.returncode == 0, r.stderr
    plain = (tmp_path / "errors.png").read_bytes()
    r = run(case, tmp_path / "map3.png", "--estimate", "est=%s" % estimate, "--errors",
            tmp_path / "shaded.png", "--status", status)
    assert r.returncode == 0, r.stderr
    shaded = (tmp_path / "shaded.png").read_bytes()
    assert shaded[:8] == b"\x89PNG\r\n\x1a\n"
    assert shaded != plain


def test_the_script_refuses_a_bad_status_file_before_drawing(small_case, tmp_path):
    case, estimate, status = small_case
    status.write_text(HEADER + "1,tracking,1,0,0,0,0\n")
    r = run(case, tmp_path / "map.png", "--estimate", "est=%s" % estimate, "--errors",
            tmp_path / "errors.png", "--status", status)
    assert r.returncode == 2
    assert "status.csv:2: has 7 fields" in r.stderr
    assert not (tmp_path / "map.png").exists()
    r = run(case, tmp_path / "map.png", "--status", status)  # --status without --errors
    assert r.returncode == 2
    assert "--errors" in r.stderr
