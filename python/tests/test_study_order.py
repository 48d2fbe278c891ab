"""The order in which the engine hands runs to the workers: longest log first."""

import dataclasses
import gzip

from bioloc.study.cases import expected_cost

from test_study_spec import issue_spec, plan_of  # noqa: F401 (a fixture)


def test_expected_cost_reads_a_gzip_logs_uncompressed_size(issue_spec, tmp_path):
    case = plan_of(issue_spec).runs[0].case
    text = b"ODOM 0 0 0 0 0 0 1.0 robot 1.0\n" * 5000
    plain = tmp_path / "run.log"
    plain.write_bytes(text)
    packed = tmp_path / "run.log.gz"
    packed.write_bytes(gzip.compress(text))
    assert packed.stat().st_size < len(text) / 10
    assert expected_cost(dataclasses.replace(case, log=plain)) == len(text)
    assert expected_cost(dataclasses.replace(case, log=packed)) == len(text)


def test_the_longer_real_log_ranks_first(issue_spec):
    costs = {}
    for run in plan_of(issue_spec).runs:
        costs[run.case.name] = expected_cost(run.case)
    assert set(costs) == {"sim-maze-tracking", "fr079-tracking"}
    # Freiburg 079 takes about three times as long per run as the simulated maze.
    assert costs["fr079-tracking"] > costs["sim-maze-tracking"]
