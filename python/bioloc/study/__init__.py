"""bioloc.study: comparison studies of the bioloc localizers at scale, on Dask.

A study is data flowing down: a spec (YAML, docs/STUDIES.md) -> a plan (the grid
expanded, one run id per run, the ids already in the table dropped) -> Dask tasks (one
run each, calling the bioloc module) -> rows appended atomically -> a report.

- load_spec(path): the checked spec (SpecError names the file and key).
- prepare_cases(spec, cache), make_plan(spec, cases): the runs, in spec order.
- run_study(spec, output, ...): run what the table lacks; returns a StudyResult.
- write_report(directory): report.md and its PNG figures.

Command line: python3 -m bioloc.study run|plan|report (see --help).
"""

from .cases import Case, CasePreparationError, prepare_cases
from .engine import StudyError, StudyResult, run_study
from .plan import Plan, PlannedRun, make_plan
from .spec import Spec, SpecError, load_spec


def write_report(directory):
    """report.md with its figures for the study in `directory`; returns its path."""
    from .report import write_report as _write

    return _write(directory)


__all__ = ["Case", "CasePreparationError", "Plan", "PlannedRun", "Spec", "SpecError",
           "StudyError", "StudyResult", "load_spec", "make_plan", "prepare_cases",
           "run_study", "write_report"]
