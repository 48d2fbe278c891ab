"""bioloc.evaluate against `bioloc evaluate --json`."""

import json
import subprocess

import pytest

import bioloc


def test_evaluate_matches_cli(cli, case_dir, cli_runs, tmp_path):
    out = tmp_path / "result.json"
    subprocess.run(
        [cli, "evaluate", "--estimate", str(cli_runs["posecell"]), "--groundtruth",
         str(case_dir / "groundtruth.tum"), "--meta", str(case_dir / "meta.json"), "--json",
         str(out)], check=True, capture_output=True, text=True)
    expected = json.loads(out.read_text())
    got = bioloc.evaluate(cli_runs["posecell"], case_dir / "groundtruth.tum",
                          meta=case_dir / "meta.json")
    assert got == expected
    assert got["whole_run"]["n"] > 1000


def test_evaluate_arrays(case_dir, cli_runs, python_runs):
    from_file = bioloc.evaluate(cli_runs["posecell"], case_dir / "groundtruth.tum")
    from_array = bioloc.evaluate(python_runs["posecell"], str(case_dir / "groundtruth.tum"))
    assert from_array.keys() == from_file.keys()
    assert from_array["whole_run"]["n"] == from_file["whole_run"]["n"]
    assert from_array["whole_run"]["mean_dist"] == pytest.approx(
        from_file["whole_run"]["mean_dist"], abs=1e-5)


def test_evaluate_bad_tum(tmp_path, case_dir):
    bad = tmp_path / "bad.tum"
    bad.write_text("1 2 3\n")
    with pytest.raises(bioloc.InputError, match=r"bad\.tum:1"):
        bioloc.evaluate(bad, case_dir / "groundtruth.tum")


@pytest.fixture(scope="module")
def hall_kidnap_run(cli, data_dir, tmp_path_factory):
    """A pose-cell run of the symmetric hall's kidnap case with its status files."""
    case = data_dir / "sim-hall-kidnap"
    out = tmp_path_factory.mktemp("hall")
    files = {"tum": out / "est.tum", "status": out / "status.csv", "hyp": out / "hyp.csv"}
    subprocess.run(
        [cli, "localize", "--case", str(case), "--output", str(files["tum"]), "--status",
         str(files["status"]), "--hypotheses", str(files["hyp"]), "--threads", "1", "--quiet"],
        check=True, capture_output=True, text=True)
    return case, files


def test_evaluate_status_matches_cli(cli, hall_kidnap_run, tmp_path):
    case, files = hall_kidnap_run
    out = tmp_path / "result.json"
    subprocess.run(
        [cli, "evaluate", "--estimate", str(files["tum"]), "--groundtruth",
         str(case / "groundtruth.tum"), "--meta", str(case / "meta.json"), "--status",
         str(files["status"]), "--hypotheses", str(files["hyp"]), "--json", str(out)],
        check=True, capture_output=True, text=True)
    expected = json.loads(out.read_text())
    got = bioloc.evaluate(files["tum"], case / "groundtruth.tum", meta=case / "meta.json",
                          status=files["status"], hypotheses=files["hyp"])
    assert got == expected
    assert got["status"]["poses"] > 100
    assert len(got["status"]["kidnap_detection"]) == 2
    # The hall's meta.json says when its cue is in view: scored only with it.
    assert got["status"]["cue"]


def test_evaluate_status_rows_must_pair_with_the_estimate(hall_kidnap_run, tmp_path):
    case, files = hall_kidnap_run
    lines = files["status"].read_text().splitlines(keepends=True)
    short = tmp_path / "short.csv"
    short.write_text("".join(lines[:-1]))
    with pytest.raises(bioloc.InputError, match=r"short\.csv: has \d+ rows but .*est\.tum"):
        bioloc.evaluate(files["tum"], case / "groundtruth.tum", status=short)
    with pytest.raises(bioloc.ConfigError, match="needs status="):
        bioloc.evaluate(files["tum"], case / "groundtruth.tum", hypotheses=files["hyp"])
