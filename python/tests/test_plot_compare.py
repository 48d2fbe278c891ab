"""scripts/plot_compare.py: the error figure, one panel per method shaded by its status."""

import pathlib
import subprocess
import sys

import pytest

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "scripts" / "plot_compare.py"
HEADER = "stamp,status,confidence,cov_xx,cov_xy,cov_yy,cov_yawyaw,hypotheses\n"

pytest.importorskip("matplotlib")


@pytest.fixture(scope="module")
def compared(cli, data_dir, tmp_path_factory):
    """`bioloc compare` of both methods on the maze's kidnap case, without figures."""
    out = tmp_path_factory.mktemp("compare") / "out"
    subprocess.run(
        [cli, "compare", "--case", str(data_dir / "sim-maze-kidnap"), "--methods",
         "posecell,mcl", "--runs", "1", "--threads", "1", "--no-plots", "--output", str(out)],
        check=True, capture_output=True, text=True)
    return out


def draw(out):
    return subprocess.run([sys.executable, str(SCRIPT), str(out)], capture_output=True,
                          text=True)


def test_the_error_figure_is_shaded_by_each_methods_status(compared):
    statuses = sorted(p.name for p in compared.glob("*-status.csv"))
    assert statuses == ["mcl-run1-status.csv", "posecell-run1-status.csv"]
    r = draw(compared)
    assert r.returncode == 0, r.stderr
    shaded = (compared / "errors.png").read_bytes()
    assert shaded[:8] == b"\x89PNG\r\n\x1a\n"
    for name in ("trajectories.png", "kidnap.png"):
        assert (compared / name).stat().st_size > 0
    # Without the status files the same errors give a different (unshaded) figure.
    moved = {}
    for name in statuses:
        moved[name] = (compared / name).read_bytes()
        (compared / name).unlink()
    try:
        r = draw(compared)
        assert r.returncode == 0, r.stderr
        assert (compared / "errors.png").read_bytes() != shaded
    finally:
        for name, data in moved.items():
            (compared / name).write_bytes(data)


def test_a_bad_status_file_is_named_with_its_line(compared):
    status = compared / "mcl-run1-status.csv"
    good = status.read_bytes()
    status.write_text(HEADER + "1,tracking,1,0,0,0,0,1\n2,sure,1,0,0,0,0,1\n")
    try:
        r = draw(compared)
        assert r.returncode == 2
        assert "mcl-run1-status.csv:3: status 'sure'" in r.stderr
    finally:
        status.write_bytes(good)


def test_figures_never_replace_a_directory(compared):
    figure = compared / "errors.png"
    saved = figure.read_bytes() if figure.exists() else None
    figure.unlink(missing_ok=True)
    figure.mkdir()
    try:
        r = draw(compared)
        assert r.returncode == 2
        assert r.stderr.startswith("plot_compare.py: ") and "errors.png" in r.stderr
        assert len(r.stderr.strip().splitlines()) == 1
        assert figure.is_dir()
    finally:
        figure.rmdir()
        if saved is not None:
            figure.write_bytes(saved)
