"""python3 -m bioloc.study run|plan|report: the command line of the study engine."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

EXAMPLES = """\
examples:
  python3 -m bioloc.study run docs/results/study.yaml --output results/study
  python3 -m bioloc.study run SPEC.yaml --output DIR --scheduler tcp://HOST:8786
  python3 -m bioloc.study plan SPEC.yaml
  python3 -m bioloc.study report results/study
"""


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="python3 -m bioloc.study",
        description="Comparison studies of the bioloc localizers on Dask (docs/STUDIES.md).",
        epilog=EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)

    run = sub.add_parser("run", help="run a study spec into an output directory",
                         description="Run every run of SPEC not yet in DIR's table; rows go "
                         "to DIR/runs.jsonl and DIR/runs.csv in spec order.")
    run.add_argument("spec", type=Path, help="the study spec (YAML)")
    run.add_argument("--output", "-o", type=Path, required=True, help="results directory")
    where = run.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                       help="an existing Dask scheduler (default: a LocalCluster here)")
    where.add_argument("--scheduler-file", type=Path, metavar="FILE",
                       help="the scheduler file of an existing Dask cluster")
    run.add_argument("--workers", type=int, default=None,
                     help="LocalCluster worker processes (default: one per core)")
    run.add_argument("--start-method", default="auto",
                     choices=("auto", "fork", "spawn", "forkserver"),
                     help="how the LocalCluster starts its workers (default auto: fork when "
                     "this process has no other thread, else spawn; docs/STUDIES.md)")
    run.add_argument("--ship-cases", action="store_true",
                     help="send each case's files to the workers as bytes instead of "
                     "letting them read the paths (no shared file system)")
    run.add_argument("--no-timing", dest="timing", action="store_false",
                     help="leave the measured cost columns out (byte-identical tables)")
    run.add_argument("--allow-failures", action="store_true",
                     help="exit 0 even if some runs failed")
    run.add_argument("--quiet", action="store_true", help="no progress bar")
    run.add_argument("--worker-timeout", type=float, default=120.0, metavar="S",
                     help="give up the remaining runs after S seconds without any worker")

    plan = sub.add_parser("plan", help="expand a spec and print its runs, running none")
    plan.add_argument("spec", type=Path)
    plan.add_argument("--output", "-o", type=Path, default=None,
                      help="where generated cases are cached (default: none may be needed)")
    plan.add_argument("--count", action="store_true", help="print only the number of runs")

    report = sub.add_parser("report", help="write DIR/report.md and its figures")
    report.add_argument("directory", type=Path, help="a study's output directory")
    return ap


def _run(args) -> int:
    from .engine import run_study

    result = run_study(args.spec, args.output, scheduler=args.scheduler,
                       scheduler_file=args.scheduler_file, workers=args.workers,
                       ship_cases=args.ship_cases, timing=args.timing,
                       progress=not args.quiet, worker_timeout=args.worker_timeout,
                       start_method=args.start_method)
    print(f"bioloc.study: {result.planned} runs: {result.skipped} already done, "
          f"{result.ran} run now ({result.run_seconds:.1f} s), {len(result.failed)} failed; "
          f"table in {result.output / 'runs.csv'} ({result.seconds:.1f} s in all)",
          file=sys.stderr)
    for row in result.failed:
        print(f"  failed: {row['run_id']} {row['case']} {row['method']} seed {row['seed']}: "
              f"{row.get('error')}", file=sys.stderr)
    return 1 if result.failed and not args.allow_failures else 0


def _plan(args) -> int:
    import tempfile

    from .cases import prepare_cases
    from .plan import make_plan
    from .spec import load_spec

    start = time.perf_counter()
    spec = load_spec(args.spec)
    with tempfile.TemporaryDirectory() as tmp:
        cache = args.output / "cases" if args.output else Path(tmp)
        cases = prepare_cases(spec, cache)
        plan = make_plan(spec, cases)
    seconds = time.perf_counter() - start
    if not args.count:
        for r in plan.runs:
            setting = " ".join(f"{k}={v}" for k, v in r.setting)
            print(f"{r.run_id} {r.case.name} {r.method.name} seed {r.seed} {setting}".rstrip())
    print(f"{len(plan.runs)} runs planned in {seconds:.3f} s", file=sys.stderr)
    return 0


def _report(args) -> int:
    from .report import write_report

    path = write_report(args.directory)
    print(f"bioloc.study: wrote {path}", file=sys.stderr)
    return 0


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit code: 0 ok, 1 runs failed or a runtime error, 2 bad
    input (spec, options, paths), 130 interrupted."""
    from .cases import CasePreparationError
    from .engine import StudyError
    from .spec import SpecError

    args = _parser().parse_args(argv)
    try:
        return {"run": _run, "plan": _plan, "report": _report}[args.command](args)
    except (SpecError, StudyError) as e:
        print(f"bioloc.study: error: {e}", file=sys.stderr)
        return 2
    except CasePreparationError as e:
        print(f"bioloc.study: error: {args.spec}: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("bioloc.study: interrupted; the finished runs are in the table, run the same "
              "command again to continue", file=sys.stderr)
        return 130
    except (OSError, ValueError) as e:
        print(f"bioloc.study: error: {' '.join(str(e).split())}", file=sys.stderr)
        return 1
