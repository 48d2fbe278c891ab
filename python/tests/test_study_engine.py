"""bioloc.study on real Dask clusters: equality with single runs, failures, resume after a
kill of the client, a worker killed mid-run, and a scheduler with workers started as
separate `dask` processes. One small study (12 runs on bundled, simulated and broken
cases) is run several ways; every way must give the same table."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time

import psutil
import pytest

import bioloc
from bioloc.study import run_study
from bioloc.study.table import metrics_from_evaluation


def write_tum(path, trajectory):
    """A TUM writer of its own, as frontend writeTum formats (%.6f positions, the yaw as a
    quaternion with %.9f): the reference the study's estimates must match."""
    from math import cos, sin

    with open(path, "w") as f:
        f.write("# timestamp x y z qx qy qz qw\n")
        for t, x, y, yaw in trajectory.tolist():
            f.write("%.6f %.6f %.6f 0 0 0 %.9f %.9f\n" % (t, x, y, sin(yaw / 2), cos(yaw / 2)))

SPEC = """\
name: engine-test
cases:
  - {bundled}
  - {{simulate: {{world: maze, scenario: kidnap, seeds: [3], duration: 60, beams: 90}}}}
  - {{path: {broken}, name: broken}}
methods:
  - {{name: pc, method: posecell}}
  - {{name: mcl, method: mcl, config: {{mcl: {{max_particles: 1000}}}}}}
seeds: [0, 1]
"""


@pytest.fixture(scope="session")
def study_spec(tmp_path_factory, data_dir, cli):
    os.environ.setdefault("BIOLOC_CLI", cli)
    root = tmp_path_factory.mktemp("study")
    broken = root / "broken-case"
    shutil.copytree(data_dir / "sim-maze-tracking", broken)
    # A log that goes bad half-way: the runs start, then raise InputError.
    lines = (broken / "run.log").read_text().splitlines(keepends=True)
    half = len(lines) // 2
    (broken / "run.log").write_text("".join(lines[:half]) + "FLASER 3 1.0 oops\n"
                                    + "".join(lines[half:]))
    spec = root / "study.yaml"
    spec.write_text(SPEC.format(bundled=data_dir / "sim-maze-tracking", broken=broken))
    return spec


@pytest.fixture(scope="session")
def reference(study_spec):
    """The study on a 2-worker LocalCluster, in this process, without timing."""
    out = study_spec.parent / "reference"
    result = run_study(study_spec, out, workers=2, timing=False, progress=False)
    return out, result


def study_cli(spec, out, *extra, wait=True, **kwargs):
    cmd = [sys.executable, "-m", "bioloc.study", "run", str(spec), "--output", str(out), *extra]
    if not wait:
        return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                start_new_session=True, **kwargs)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=180, **kwargs)


def journal_lines(path):
    try:
        return path.read_bytes().count(b"\n")
    except FileNotFoundError:
        return 0


def wait_for(predicate, timeout=90.0, what="condition", proc=None):
    """Wait until predicate() holds; fail at once, with its output, if `proc` ends first."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return
        if proc is not None and proc.poll() is not None:
            out, err = proc.communicate()
            raise AssertionError(f"the study ended (exit {proc.returncode}) before {what}: "
                                 f"{out[-1000:]} {err[-3000:]}")
        time.sleep(0.02)
    raise AssertionError(f"timed out waiting for {what}")


def kill_tree(processes):
    for p in processes:
        try:
            p.kill()
        except psutil.NoSuchProcess:
            pass
    psutil.wait_procs(processes, timeout=10)


def test_table_equals_each_run_alone(reference, study_spec, data_dir, cli, tmp_path):
    out, result = reference
    assert result.planned == 12 and result.ran == 12 and result.skipped == 0
    rows = result.rows
    assert [(r["case"], r["method"], r["seed"]) for r in rows] == [
        (c, m, s) for c in ("sim-maze-tracking", "sim-maze-kidnap-s3", "broken")
        for m in ("pc", "mcl") for s in (0, 1)]
    ok = [r for r in rows if r["status"] == "ok"]
    assert len(ok) == 8
    sim = next(p for p in (out / "cases").iterdir() if p.name.startswith("sim-maze-kidnap-s3-"))
    roots = {"sim-maze-tracking": data_dir / "sim-maze-tracking", "sim-maze-kidnap-s3": sim}
    configs = {"pc": None, "mcl": {"mcl": {"max_particles": 1000}}}
    for row in ok:
        root = roots[row["case"]]
        meta = json.loads((root / "meta.json").read_text())
        marks = root / "landmarks.txt"
        trajectory = bioloc.localize_log(
            bioloc.Map.load(root / "map.yaml"), root / "run.log", method=row["algorithm"],
            initial_pose=tuple(meta["initial_pose"]), initial_sigma=tuple(meta["initial_sigma"]),
            landmarks=marks if marks.exists() else None, config=configs[row["method"]],
            threads=1, seed=row["seed"])
        write_tum(tmp_path / "est.tum", trajectory)
        alone = metrics_from_evaluation(
            bioloc.evaluate(tmp_path / "est.tum", root / "groundtruth.tum", root / "meta.json"))
        for key, value in alone.items():
            assert row[key] == value, (row["run_id"], key)
    kidnap = [r for r in ok if r["case"] == "sim-maze-kidnap-s3"]
    assert all(r["kidnaps"] == 2 for r in kidnap)
    # `bioloc compare` scores the same runs the same (its CSV has 6 decimals).
    subprocess.run([cli, "compare", "--case", str(data_dir / "sim-maze-tracking"), "--methods",
                    "posecell", "--runs", "2", "--seed", "0", "--threads", "1", "--no-plots",
                    "--quiet", "--output", str(tmp_path / "cmp")], check=True,
                   capture_output=True)
    compare = (tmp_path / "cmp" / "results.csv").read_text().splitlines()[1:]
    for line, row in zip(compare, [r for r in ok if r["case"] == "sim-maze-tracking"
                                   and r["method"] == "pc"]):
        fields = line.split(",")
        assert float(fields[6]) == pytest.approx(row["mean_dist"], abs=5e-7)
        assert float(fields[7]) == pytest.approx(row["rmse_dist"], abs=5e-7)


def test_failing_runs_become_failed_rows(reference):
    _, result = reference
    failed = [r for r in result.rows if r["status"] != "ok"]
    assert [r["case"] for r in failed] == ["broken"] * 4
    assert result.failed == failed
    for r in failed:
        assert "\n" not in r["error"] and "run.log:" in r["error"]
        assert r.get("mean_dist") is None


def test_resume_after_the_client_is_killed_and_a_worker_killed_mid_run(study_spec, reference,
                                                                       tmp_path):
    """Both failures in one study, to pay for one cluster less: the client is killed with
    SIGKILL after three runs; the rerun (shipping the cases as bytes) loses a worker process
    while it runs a task. The table must come out as if nothing had happened."""
    out = tmp_path / "resumed"
    proc = study_cli(study_spec, out, "--no-timing", "--workers", "2", "--quiet",
                     "--start-method", "spawn", wait=False)
    journal = out / "runs.jsonl"
    try:
        wait_for(lambda: journal_lines(journal) >= 3, what="three finished runs", proc=proc)
        children = psutil.Process(proc.pid).children(recursive=True)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
    finally:
        proc.kill()
        proc.communicate()
    kill_tree(children)
    done = journal_lines(journal)
    assert 3 <= done < 12, "the client was not killed mid-study"
    # Failed rows (the broken case's) are run again, so only the good ones count as done.
    done_ok = sum(json.loads(line)["status"] == "ok"
                  for line in journal.read_text().splitlines())

    proc = study_cli(study_spec, out, "--no-timing", "--workers", "2", "--ship-cases",
                     wait=False)
    killed = None
    try:
        wait_for(lambda: journal_lines(journal) > done, what="a resumed run", proc=proc)
        # The default start method forks the single-threaded client: its workers carry
        # the client's own command line (spawned ones would run spawn_main).
        client = psutil.Process(proc.pid)
        workers = [p for p in client.children() if p.cmdline() == client.cmdline()]
        assert len(workers) == 2, [p.cmdline() for p in client.children()]

        def kill_a_busy_worker():
            nonlocal killed
            for w in workers:
                before = sum(w.cpu_times()[:2])
                time.sleep(0.05)
                if sum(w.cpu_times()[:2]) - before > 0.02:  # running a task right now
                    w.kill()
                    killed = w
                    return True
            return False

        wait_for(kill_a_busy_worker, timeout=30, what="a busy worker")
        _, stderr = proc.communicate(timeout=180)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert killed is not None and not killed.is_running()
    assert proc.returncode == 1, stderr  # the broken case's runs failed
    assert f"{done_ok} already done" in stderr, stderr[-2000:]
    assert "failed 4" in stderr and "12/12" in stderr  # the progress bar
    listed = [line for line in stderr.splitlines() if line.startswith("  failed: ")]
    assert len(listed) == 4 and all(" broken " in line for line in listed), stderr
    ids = [json.loads(line)["run_id"] for line in journal.read_text().splitlines()]
    assert len(ids) == 12 == len(set(ids))
    assert (out / "runs.csv").read_bytes() == (reference[0] / "runs.csv").read_bytes()


def test_scheduler_and_workers_as_separate_dask_processes(study_spec, reference, tmp_path):
    dask = shutil.which("dask") or pytest.fail("no dask command (python3-distributed)")
    scheduler_file = tmp_path / "scheduler.json"
    common = ["--no-dashboard"]
    env = dict(os.environ)
    started = [subprocess.Popen([dask, "scheduler", "--scheduler-file", str(scheduler_file),
                                 "--host", "127.0.0.1", "--port", "0", *common], env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        wait_for(scheduler_file.exists, timeout=60, what="the scheduler file")
        for name in ("w1", "w2"):
            started.append(subprocess.Popen(
                [dask, "worker", "--scheduler-file", str(scheduler_file), "--nthreads", "1",
                 "--nworkers", "1", "--name", name, *common], env=env,
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        from distributed import Client
        with Client(scheduler_file=str(scheduler_file), timeout=30) as client:
            client.wait_for_workers(2, timeout=60)
        out = tmp_path / "external"
        result = run_study(study_spec, out, scheduler_file=scheduler_file, progress=False)
        assert result.ran == 12 and len(result.failed) == 4
        workers = {r["worker"].rsplit(":", 1)[1] for r in result.rows if "worker" in r}
        assert workers <= {str(p.pid) for p in started[1:]} | {
            str(c.pid) for p in started[1:] for c in psutil.Process(p.pid).children()}
        run_study(study_spec, out, scheduler_file=scheduler_file, progress=False, timing=False)
        assert (out / "runs.csv").read_bytes() == (reference[0] / "runs.csv").read_bytes()
    finally:
        for p in reversed(started):
            p.terminate()
        for p in started:
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def test_report_writes_markdown_and_figures(reference, tmp_path):
    out = tmp_path / "report"
    shutil.copytree(reference[0], out, ignore=shutil.ignore_patterns("cases"))
    path = bioloc.study.write_report(out)
    text = path.read_text()
    for section in ("Mean error per case and method", "Convergence and kidnap recovery",
                    "Table I layout", "Failed runs"):
        assert section in text
    assert "sim-maze-kidnap-s3" in text
    for png in ("errors.png", "convergence.png"):
        assert (out / png).stat().st_size > 1000
    recovered = any(r.get("kidnaps_recovered") for r in reference[1].rows)
    assert (out / "recovery.png").exists() == recovered
    assert not (out / "pareto.png").exists()  # no cost columns under --no-timing
