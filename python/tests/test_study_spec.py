"""bioloc.study without a cluster: spec checks, planning, run ids, the journal."""

import os
import subprocess
import sys
import textwrap

import pytest

from bioloc.study import SpecError, load_spec, make_plan, prepare_cases
from bioloc.study.atomic import Journal, read_journal

ISSUE_SPEC = """\
cases: [{sim}, {fr079}]
methods:
  - {{name: pc, method: posecell}}
  - {{name: mcl, method: mcl, config: {{mcl: {{max_particles: 5000}}}}}}
grid:
  one_at_a_time: {{posecell.observation_gamma: [5, 10]}}
seeds: [0, 1]
"""


def write(tmp_path, text, name="spec.yaml"):
    p = tmp_path / name
    p.write_text(textwrap.dedent(text))
    return p


@pytest.fixture
def issue_spec(tmp_path, data_dir):
    return write(tmp_path, ISSUE_SPEC.format(sim=data_dir / "sim-maze-tracking",
                                             fr079=data_dir / "fr079-tracking"))


def plan_of(path):
    spec = load_spec(path)
    return make_plan(spec, prepare_cases(spec, path.parent / "cases"))


def test_issue_spec_plans_twelve_runs_in_spec_order(issue_spec):
    plan = plan_of(issue_spec)
    got = [(r.case.name, r.method.name, dict(r.setting).get("posecell.observation_gamma"),
            r.seed) for r in plan.runs]
    expected = []
    for case in ("sim-maze-tracking", "fr079-tracking"):
        expected += [(case, "pc", g, s) for g in (5, 10) for s in (0, 1)]
        expected += [(case, "mcl", None, s) for s in (0, 1)]
    assert got == expected
    assert plan.parameters == ["posecell.observation_gamma"]
    assert len({r.run_id for r in plan.runs}) == 12


def test_run_ids_are_stable_and_follow_content_not_path(issue_spec, tmp_path, data_dir):
    first = [r.run_id for r in plan_of(issue_spec).runs]
    assert first == [r.run_id for r in plan_of(issue_spec).runs]
    # The same case content elsewhere gives the same ids; a changed byte changes them.
    import shutil
    copy = tmp_path / "copy"
    shutil.copytree(data_dir / "sim-maze-tracking", copy)
    spec = write(tmp_path, ISSUE_SPEC.format(sim=copy, fr079=data_dir / "fr079-tracking"), "b.yaml")
    assert [r.run_id for r in plan_of(spec).runs] == first
    with open(copy / "groundtruth.tum", "a") as f:
        f.write("\n")
    changed = [r.run_id for r in plan_of(spec).runs]
    assert changed[:6] != first[:6] and changed[6:] == first[6:]


def test_override_equal_to_default_is_the_same_run(tmp_path, data_dir):
    default_gamma = 10  # docs/PARAMETERS.md; config_yaml() is asked below to be sure
    import bioloc
    import yaml
    assert yaml.safe_load(bioloc.config_yaml())["posecell"]["observation_gamma"] == default_gamma
    spec = write(tmp_path, f"""\
        cases: [{data_dir / 'sim-maze-tracking'}]
        methods: [{{name: pc, method: posecell}}]
        grid: {{base: true, one_at_a_time: {{posecell.observation_gamma: [10, 20]}}}}
        runs: 2
        """)
    plan = plan_of(spec)
    assert plan.duplicates == 2
    assert [(dict(r.setting), r.seed) for r in plan.runs] == [
        ({}, 1), ({}, 2), ({"posecell.observation_gamma": 20}, 1),
        ({"posecell.observation_gamma": 20}, 2)]


def test_product_grid_and_method_sections(tmp_path, data_dir):
    spec = write(tmp_path, f"""\
        cases: [{data_dir / 'sim-maze-tracking'}]
        methods: [{{method: posecell}}, {{method: mcl}}]
        grid:
          product: {{posecell.observation_gamma: [5, 20], mcl.max_particles: [1000, 3000]}}
        seeds: [0]
        """)
    plan = plan_of(spec)
    pc = [dict(r.setting) for r in plan.runs if r.method.name == "posecell"]
    mcl = [dict(r.setting) for r in plan.runs if r.method.name == "mcl"]
    assert pc == [{"posecell.observation_gamma": 5}, {"posecell.observation_gamma": 20}]
    assert mcl == [{"mcl.max_particles": 1000}, {"mcl.max_particles": 3000}]


BAD_SPECS = [
    ("cases: [CASE]\nmethods: [{method: posecell}]\nseedz: [1]\n", "seedz", "unknown key"),
    ("cases: [CASE]\nmethods: [{method: posecell}]\n"
     "grid: {one_at_a_time: {posecell.no_such: [1]}}\n", "grid.one_at_a_time.posecell.no_such",
     "unknown parameter"),
    ("cases: [CASE]\nmethods: [{method: posecell}]\n"
     "grid: {product: {posecell.observation_gamma: [-1]}}\n",
     "grid.product.posecell.observation_gamma[0]", "observation_gamma"),
    ("cases: [CASE]\nmethods: [{method: posecell}]\n"
     "grid: {product: {posecell.observation_gamma: []}}\n",
     "grid.product.posecell.observation_gamma", "non-empty list"),
    ("cases: [CASE]\nmethods: [{method: posecell}]\ngrid: {product: {gamma: [1]}}\n",
     "grid.product.gamma", "section.key"),
    ("cases: [CASE, /no/such/case]\nmethods: [{method: posecell}]\n", "cases[1].path",
     "no case directory"),
    ("cases: [CASE]\nmethods: [{method: posecell, config: {mcl: {max_particles: 0}}}]\n",
     "methods[0].config", "max_particles"),
    ("cases: [CASE]\nmethods: [{method: slam}]\n", "methods[0].method", "not one of"),
    ("cases: [CASE]\nmethods: [{method: posecell}, {method: posecell}]\n", "methods[1].name",
     "also methods[0]"),
    ("cases: [CASE]\nmethods: [{method: posecell}]\nseeds: [1, 1]\n", "seeds", "twice"),
    ("cases: [CASE]\ncases: [CASE]\nmethods: [{method: posecell}]\n", "", "given twice"),
    ("cases: [{simulate: {world: moon}}]\nmethods: [{method: posecell}]\n",
     "cases[0].simulate.world", "not one of"),
]


@pytest.mark.parametrize("text,key,what", BAD_SPECS)
def test_bad_spec_is_one_line_naming_file_and_key(tmp_path, data_dir, text, key, what):
    spec = write(tmp_path, text.replace("CASE", str(data_dir / "sim-maze-tracking")))
    with pytest.raises(SpecError) as e:
        load_spec(spec)
    message = str(e.value)
    assert "\n" not in message
    assert message.startswith(str(spec))
    assert key in message and what in message


def test_cli_rejects_a_bad_spec_before_any_run(tmp_path, data_dir):
    spec = write(tmp_path, f"cases: [{data_dir / 'sim-maze-tracking'}]\n"
                 "methods: [{method: posecell}]\ngrid: {one_at_a_time: {posecell.nope: [1]}}\n")
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, "-m", "bioloc.study", "run", str(spec), "-o", str(out)],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and str(spec) in lines[0] and "posecell.nope" in lines[0]
    assert not out.exists()


def test_journal_ignores_a_partial_last_line_and_repairs_it(tmp_path):
    path = tmp_path / "runs.jsonl"
    with Journal(path) as j:
        j.append({"run_id": "a", "status": "ok"})
        j.append({"run_id": "b", "status": "ok"})
    with open(path, "ab") as f:  # a write cut short by a kill
        f.write(b'{"run_id": "c", "sta')
    assert [r["run_id"] for r in read_journal(path)] == ["a", "b"]
    with Journal(path) as j:
        j.append({"run_id": "d", "status": "ok"})
    assert [r["run_id"] for r in read_journal(path)] == ["a", "b", "d"]
    assert path.read_bytes().count(b"\n") == 3
    path.write_text('{"run_id": "a"}\nnot json\n')
    with pytest.raises(ValueError, match=r"runs.jsonl:2"):
        read_journal(path)


def test_planning_two_thousand_runs_is_quick(tmp_path, data_dir):
    cases = ", ".join(str(data_dir / c) for c in (
        "sim-maze-tracking", "sim-maze-global", "sim-maze-kidnap", "fr079-tracking",
        "fr079-kidnap"))
    spec = write(tmp_path, f"""\
        cases: [{cases}]
        methods: [{{name: pc, method: posecell}}, {{name: mcl, method: mcl}}]
        grid:
          one_at_a_time:
            posecell.observation_gamma: [3, 5, 7, 12, 15, 20, 25, 30, 40]
            posecell.excitation_sigma_xy: [0.05, 0.08, 0.12, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.5]
            mcl.max_particles: [1000, 1500, 2500, 3000, 4000, 5000, 6000, 7000, 8000, 9000,
                                10000, 11000, 12000, 13000, 14000, 15000, 16000, 17000, 18000]
        seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
        """)
    # pc: 19 values + its defaults (from the mcl key); mcl: 19 + its defaults.
    import time
    start = time.perf_counter()
    plan = plan_of(spec)
    seconds = time.perf_counter() - start
    assert len(plan.runs) == 2000
    assert seconds < 2.0, f"planning took {seconds:.2f} s"


def test_the_estimate_is_written_as_the_cli_writes_it(tmp_path, case_dir, meta, cli):
    import bioloc

    result = bioloc.run_localization(
        bioloc.Map.load(case_dir / "map.yaml"), case_dir / "run.log", method="mcl",
        initial_pose=tuple(meta["initial_pose"]), initial_sigma=tuple(meta["initial_sigma"]),
        threads=1, seed=3, estimate_path=tmp_path / "study.tum")
    subprocess.run([cli, "localize", "--case", str(case_dir), "--method", "mcl", "--seed", "3",
                    "--threads", "1", "--quiet", "--output", str(tmp_path / "cli.tum")],
                   check=True, capture_output=True)
    assert (tmp_path / "study.tum").read_bytes() == (tmp_path / "cli.tum").read_bytes()
    assert result["scans"] == len(result["trajectory"]) == 2001
    assert 0 < result["updates"] <= result["scans"]
    assert result["update_s"] <= result["wall_s"]


def test_output_checks_before_any_work(tmp_path):
    from bioloc.study.engine import StudyError, _check_output

    spec = tmp_path / "spec.yaml"
    spec.write_text("")
    _check_output(tmp_path / "new" / "deeper", spec)  # created later, parents included
    (tmp_path / "file").write_text("x")
    with pytest.raises(StudyError, match="must be a directory"):
        _check_output(tmp_path / "file", spec)
    (tmp_path / "runs.csv").write_text("")
    with pytest.raises(StudyError, match="the spec itself"):
        _check_output(tmp_path, tmp_path / "runs.csv")


def test_an_unreachable_scheduler_is_reported_before_any_work(issue_spec, tmp_path):
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, "-m", "bioloc.study", "run", str(issue_spec), "-o",
                           str(out), "--scheduler", "tcp://127.0.0.1:1"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "tcp://127.0.0.1:1" in lines[0] and "cannot reach" in lines[0]
    assert not out.exists()


def test_generated_cases_are_made_once_and_cached(tmp_path, cli):
    os.environ.setdefault("BIOLOC_CLI", cli)
    spec = write(tmp_path, """\
        cases:
          - {simulate: {world: maze, scenario: kidnap, seeds: [4], duration: 20, beams: 60},
             landmarks_from: {run_seed: 40}}
        methods: [{method: posecell}]
        """)
    loaded = load_spec(spec)
    cache = tmp_path / "cases"
    (case,) = prepare_cases(loaded, cache)
    assert case.name == "sim-maze-kidnap-s4" and case.scenario == "kidnap"
    assert case.root.parent == cache and case.kidnaps == 2
    # The view cells come from `bioloc map` over a second run through the same world.
    assert case.landmarks.name == "landmarks.txt" and case.landmarks.parent != case.root
    assert case.landmarks.read_text().startswith("bioloc-landmarks 1")
    made = sorted(p.name for p in cache.iterdir())
    stamps = {p: p.stat().st_mtime_ns for p in cache.rglob("*")}
    (again,) = prepare_cases(load_spec(spec), cache)
    assert again == case
    assert sorted(p.name for p in cache.iterdir()) == made
    assert {p: p.stat().st_mtime_ns for p in cache.rglob("*")} == stamps
