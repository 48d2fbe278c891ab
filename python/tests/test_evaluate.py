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
