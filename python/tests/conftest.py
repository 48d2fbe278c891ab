"""Shared fixtures: the bundled data, the bioloc CLI, and the CLI's runs to compare with."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def data_dir():
    d = pathlib.Path(os.environ.get("BIOLOC_DATA_DIR", SOURCE_DIR / "data"))
    assert d.is_dir(), f"no data directory {d} (set BIOLOC_DATA_DIR)"
    return d


@pytest.fixture(scope="session")
def case_dir(data_dir):
    return data_dir / "sim-maze-tracking"


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("BIOLOC_CLI")
    assert path, "set BIOLOC_CLI to the bioloc executable"
    assert os.access(path, os.X_OK), f"{path} is not executable"
    return path


@pytest.fixture(scope="session")
def meta(case_dir):
    return json.loads((case_dir / "meta.json").read_text())


@pytest.fixture(scope="session")
def cli_runs(cli, case_dir, tmp_path_factory):
    """The TUM files `bioloc localize --case ... --threads 1 --seed 0` writes, by method."""
    out = tmp_path_factory.mktemp("cli")
    runs = {}
    for method in ("posecell", "mcl"):
        tum = out / f"{method}.tum"
        subprocess.run(
            [cli, "localize", "--case", str(case_dir), "--method", method, "--output", str(tum),
             "--threads", "1", "--seed", "0", "--quiet"],
            check=True, capture_output=True, text=True)
        runs[method] = tum
    return runs


@pytest.fixture(scope="session")
def python_runs(case_dir, meta):
    """localize_log with the same inputs the CLI takes from the case directory."""
    import bioloc

    m = bioloc.Map.load(case_dir / "map.yaml")
    return {
        method: bioloc.localize_log(
            m, case_dir / "run.log", method=method, initial_pose=tuple(meta["initial_pose"]),
            initial_sigma=tuple(meta["initial_sigma"]), landmarks=case_dir / "landmarks.txt",
            threads=1, seed=0)
        for method in ("posecell", "mcl")
    }
