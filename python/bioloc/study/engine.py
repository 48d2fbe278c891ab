"""The engine: plan, skip what the table has, run the rest as Dask tasks, journal rows.

By default it starts a distributed.LocalCluster on this machine (one worker process per
core, one thread each); `scheduler` or `scheduler_file` runs the same study on a cluster
that already exists. Each finished run is appended to runs.jsonl at once, as a whole
fsynced line, so a study killed at any point loses nothing finished and a rerun goes on
where it stopped. When all runs are in, runs.jsonl and runs.csv are rewritten in spec
order. The engine never looks inside a run: task.execute does that.
"""

from __future__ import annotations

import logging
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from .atomic import Journal, read_journal, write_atomically
from .cases import Case, expected_cost, prepare_cases
from .plan import Plan, PlannedRun, make_plan
from .spec import load_spec
from .table import without_cost, write_table

OUTPUT_FILES = ("runs.jsonl", "runs.csv", "spec.yaml")
#: Times a run the cluster cancelled (not one that failed) is submitted before it is a
#: failed row.
RESUBMISSIONS = 3


class StudyError(RuntimeError):
    """A study that cannot start (bad output directory, unreachable scheduler): one line."""


@dataclass
class StudyResult:
    """What a call of run_study did."""

    output: Path
    planned: int
    skipped: int  # already in the table
    ran: int
    failed: list[dict] = field(default_factory=list)  # the failed rows, in spec order
    rows: list[dict] = field(default_factory=list)  # the whole table, in spec order
    seconds: float = 0.0  # the whole call: spec, cases, plan, cluster, runs, table
    run_seconds: float = 0.0  # from the first task submitted to the last row journaled


def _check_output(output: Path, spec_path: Path) -> None:
    if output.exists() and not output.is_dir():
        raise StudyError(f"{output}: the output must be a directory")
    for name in OUTPUT_FILES:
        target = output / name
        if target.exists() and target.resolve() == spec_path.resolve():
            raise StudyError(f"{target}: the spec itself; choose another --output")
        if target.exists() and not target.is_file():
            raise StudyError(f"{target}: exists and is not a regular file")
    existing = output.absolute()
    while not existing.exists():
        existing = existing.parent
    if not existing.is_dir() or not os.access(existing, os.W_OK):
        raise StudyError(f"{output}: not writable ({existing} is not a writable directory)")


def _task(run: PlannedRun, spec_evaluation: dict, parameters: list[str]) -> dict:
    case: Case = run.case
    row = {"run_id": run.run_id, "case": case.name, "scenario": case.scenario,
           "method": run.method.name, "algorithm": run.method.method,
           "preset": run.method.preset}
    setting = dict(run.setting)
    for p in parameters:
        row[p] = setting.get(p)
    row["seed"] = run.seed
    files = {name: str(path) for name, path in case.files().items()}
    return {
        "row": row,
        "case": {"root": str(case.root), "files": files, "log": case.log.name,
                 "digest": case.digest, "initial_pose": case.initial_pose,
                 "initial_sigma": case.initial_sigma, "laser": case.laser},
        "algorithm": run.method.method,
        "preset": run.method.preset,
        "config": run.config,
        "seed": run.seed,
        "evaluation": dict(spec_evaluation),
    }


def _probe_scheduler(scheduler: str | None, scheduler_file: Path | None) -> None:
    """Fail before any case is generated if the scheduler's address cannot be reached."""
    import json
    import socket
    from urllib.parse import urlparse

    where = str(scheduler_file or scheduler)
    address = scheduler
    if scheduler_file is not None:
        try:
            address = json.loads(scheduler_file.read_text())["address"]
        except (OSError, ValueError, KeyError, TypeError):
            raise StudyError(f"{scheduler_file}: not a Dask scheduler file (no address)") from None
    url = urlparse(address if "://" in address else f"tcp://{address}")
    if url.scheme not in ("tcp", "tls") or not url.hostname or not url.port:
        raise StudyError(f"{where}: expected a scheduler address tcp://HOST:PORT, not {address}")
    try:
        socket.create_connection((url.hostname, url.port), timeout=10).close()
    except OSError as e:
        raise StudyError(f"{where}: cannot reach the scheduler at {address} ({e})") from None


START_METHODS = ("auto", "fork", "spawn", "forkserver")


def _threads_of_this_process() -> int:
    """The process's native threads (Linux), or 0 where that cannot be read."""
    try:
        return len(os.listdir("/proc/self/task"))
    except OSError:
        return 0


def worker_start_method(requested: str) -> str:
    """How the LocalCluster starts its worker processes.

    "auto" forks while this process has only its main thread: a forked worker inherits the
    imported Dask and bioloc instead of importing them again, which halves the cluster's
    start on a small machine (about 0.7 s against 1.3 s). A process that already runs other
    threads (a thread pool of the library, say) could hand a held lock to its children, so
    then "auto" spawns fresh interpreters, Dask's own default.
    """
    if requested not in START_METHODS:
        raise StudyError(f"--start-method must be one of {', '.join(START_METHODS)}, "
                         f"not {requested!r}")
    if requested != "auto":
        return requested
    return "fork" if _threads_of_this_process() == 1 else "spawn"


def _client(scheduler: str | None, scheduler_file: Path | None, workers: int | None,
            start_method: str = "auto"):
    """A distributed Client, and the LocalCluster it owns (None for an existing cluster)."""
    import dask
    from distributed import Client, LocalCluster

    # A worker that dies mid-task has its task rerun elsewhere; only a task that kills
    # this many workers is given up as failed (distributed's KilledWorker).
    dask.config.set({"distributed.scheduler.allowed-failures": 3})
    if scheduler or scheduler_file:
        try:
            if scheduler_file:
                return Client(scheduler_file=str(scheduler_file), timeout=30), None
            return Client(scheduler, timeout=30), None
        except (OSError, TimeoutError) as e:
            where = scheduler_file or scheduler
            raise StudyError(f"{where}: cannot reach the scheduler ({e})") from None
    # Decided here, before the cluster's own threads exist.
    dask.config.set({"distributed.worker.multiprocessing-method":
                     worker_start_method(start_method)})
    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                           processes=True, dashboard_address=None,
                           silence_logs=logging.ERROR)
    return Client(cluster), cluster


def _merge(plan: Plan, journal_rows: list[dict]) -> tuple[list[dict], list[dict]]:
    """The table in spec order (the last row of each planned run id), and the journal's
    rows of run ids this spec no longer plans (kept after them, in journal order)."""
    last: dict[str, dict] = {}
    for r in journal_rows:
        last[r["run_id"]] = r
    planned = {r.run_id for r in plan.runs}
    ordered = [last[r.run_id] for r in plan.runs if r.run_id in last]
    others = [r for rid, r in last.items() if rid not in planned]
    return ordered, others


def run_study(spec_path: Path | str, output: Path | str, *, scheduler: str | None = None,
              scheduler_file: Path | str | None = None, workers: int | None = None,
              ship_cases: bool = False, timing: bool = True, progress: bool = True,
              worker_timeout: float = 120.0, start_method: str = "auto",
              log=sys.stderr) -> StudyResult:
    """Run the study of the spec at `spec_path` into the directory `output`.

    Raises SpecError or StudyError (one line) before any run for a bad spec, output or
    scheduler. Runs that fail become failed rows; they are listed in the result and run
    again by the next call. KeyboardInterrupt leaves a consistent table behind.
    """
    start = time.perf_counter()
    spec_path = Path(spec_path)
    output = Path(output)
    if scheduler and scheduler_file:
        raise StudyError("--scheduler and --scheduler-file: give one of them")
    if scheduler_file is not None and not Path(scheduler_file).is_file():
        raise StudyError(f"{scheduler_file}: no such scheduler file")
    if workers is not None and workers < 1:
        raise StudyError(f"--workers must be at least 1, not {workers}")
    worker_start_method(start_method)  # a bad value is an error before any work
    spec = load_spec(spec_path)
    _check_output(output, spec.path)
    if scheduler or scheduler_file:
        _probe_scheduler(scheduler, None if scheduler_file is None else Path(scheduler_file))
    journal_rows = read_journal(output / "runs.jsonl") if output.exists() else []
    output.mkdir(parents=True, exist_ok=True)
    cases = prepare_cases(spec, output / "cases")
    plan = make_plan(spec, cases)
    write_atomically(output / "spec.yaml", spec.text)

    finished = {r["run_id"] for r in journal_rows if r.get("status") == "ok"}
    pending = [r for r in plan.runs if r.run_id not in finished]
    skipped = len(plan.runs) - len(pending)
    if plan.duplicates:
        print(f"bioloc.study: {plan.duplicates} planned runs repeat an earlier run's id "
              "(e.g. a grid value equal to its default); each runs once", file=log)
    run_seconds = 0.0
    if pending:
        try:
            run_seconds = _execute(plan, pending, spec.evaluation, output, scheduler,
                     None if scheduler_file is None else Path(scheduler_file), workers,
                     ship_cases, timing, progress, worker_timeout, start_method,
                     len(plan.runs), skipped, log)
        except KeyboardInterrupt:
            # The table of what is finished, so the interrupted study can be read as is.
            _write(plan, output, timing, log)
            raise
    rows, others = _write(plan, output, timing, log)
    table = [r if timing else without_cost(r) for r in rows + others]
    failed = [r for r in rows if r.get("status") != "ok"]
    return StudyResult(output=output, planned=len(plan.runs), skipped=skipped,
                       ran=len(pending), failed=failed, rows=table,
                       seconds=time.perf_counter() - start, run_seconds=run_seconds)


def _write(plan: Plan, output: Path, timing: bool, log) -> tuple[list[dict], list[dict]]:
    rows, others = _merge(plan, read_journal(output / "runs.jsonl"))
    if others:
        print(f"bioloc.study: {len(others)} rows of runs this spec does not plan are kept at "
              "the end of the table", file=log)
    table = [r if timing else without_cost(r) for r in rows + others]
    write_table(output, table, plan.parameters)
    return rows, others


def _execute(plan: Plan, pending: list[PlannedRun], evaluation: dict, output: Path,
             scheduler, scheduler_file, workers, ship_cases, timing, progress,
             worker_timeout, start_method, total, skipped, log) -> float:
    """Run `pending`, journaling each row as it comes; returns the seconds from the first
    submission to the last row."""
    from concurrent.futures import CancelledError

    from distributed import wait
    from tqdm import tqdm

    from .task import execute

    client, cluster = _client(scheduler, scheduler_file, workers, start_method)
    failed = 0
    bar = tqdm(total=total, initial=skipped, unit="run", desc="runs", file=log,
               disable=not progress, dynamic_ncols=True, smoothing=0.1)
    bar.set_postfix_str("failed 0")
    futures = {}  # future -> (task, run, attempt)
    try:
        shipped = {}

        def case_data(run: PlannedRun):
            """The case's files on the cluster (scattered again if the cluster lost them)."""
            if not ship_cases:
                return None
            d = run.case.digest
            if d not in shipped or shipped[d].status != "finished":
                data = {n: p.read_bytes() for n, p in run.case.files().items()}
                # In a list: scatter() of a dict would scatter each file on its own.
                shipped[d] = client.scatter([data], broadcast=True, hash=False)[0]
            return shipped[d]

        def submit(run: PlannedRun, task: dict, attempt: int):
            # Higher priority first: the longest logs start first, so that the study does
            # not end on one long run while the other workers idle. Equal priorities run in
            # submission order, which is the spec order. The table is in spec order anyway.
            f = client.submit(execute, task, case_data(run), pure=False,
                              key=f"bioloc-run-{run.run_id}-{os.getpid()}-{time.time_ns()}",
                              priority=expected_cost(run.case))
            futures[f] = (task, run, attempt)
            return f

        for run in pending:
            case_data(run)
        # Import the task's module (the bioloc extension and its libraries) on every worker
        # now, so that start-up is not charged to the first run each worker gets.
        client.run(_warm_up)
        first_submit = time.perf_counter()
        remaining = {submit(run, _task(run, evaluation, plan.parameters), 1) for run in pending}
        no_worker_since = None
        with Journal(output / "runs.jsonl") as journal:
            while remaining:
                try:
                    done, remaining = wait(remaining, timeout=5, return_when="FIRST_COMPLETED")
                except CancelledError:
                    # The cluster dropped some tasks, e.g. when a dying worker took the only
                    # copy of their inputs with it: take those out and handle them below.
                    done = {f for f in remaining if f.cancelled()}
                    remaining -= done
                for f in done:
                    task, run, attempt = futures[f]
                    if f.cancelled() and attempt < RESUBMISSIONS:
                        remaining.add(submit(run, task, attempt + 1))
                        continue
                    row = _row_of(f, task)
                    journal.append(row if timing else without_cost(row))
                    if row["status"] != "ok":
                        failed += 1
                        bar.set_postfix_str(f"failed {failed}")
                    bar.update(1)
                if not done:
                    # Never hang on a cluster whose workers are all gone.
                    if client.scheduler_info().get("workers"):
                        no_worker_since = None
                    elif no_worker_since is None:
                        no_worker_since = time.monotonic()
                    elif time.monotonic() - no_worker_since > worker_timeout:
                        for f in remaining:
                            row = dict(futures[f][0]["row"], status="failed",
                                       error=f"no worker for {worker_timeout:.0f} s")
                            journal.append(row)
                            failed += 1
                        remaining = set()
        return time.perf_counter() - first_submit
    finally:
        bar.close()
        for f in futures:
            if not f.done():
                f.cancel()
        client.close(timeout=10)
        if cluster is not None:
            cluster.close(timeout=10)


def _warm_up() -> None:
    import importlib

    importlib.import_module("bioloc.study.task")


def _row_of(future, task: dict) -> dict:
    from distributed import KilledWorker

    try:
        return future.result()
    except KilledWorker as e:
        times = e.args[2] if len(e.args) > 2 else "several"
        return dict(task["row"], status="failed",
                    error=f"the worker process running this run died {times} times "
                    "(distributed.KilledWorker); it was given up")
    except Exception as e:  # noqa: BLE001 - a task that could not even run is a failed row
        from .task import MAX_ERROR

        text = f"{type(e).__name__}: {' '.join(str(e).split())}"
        return dict(task["row"], status="failed", error=text[:MAX_ERROR])
