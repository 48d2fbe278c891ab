"""The results table: one row per run, as runs.jsonl and runs.csv, in spec order.

A row holds what the run was (case, scenario, method, preset, each grid parameter, seed),
its status (ok or failed, with the one-line error), every metric of `bioloc evaluate
--json`, the run's counts, and, unless the study runs with --no-timing, what it cost.
Everything but the cost columns is a pure function of the run, so the same spec gives
the same table byte for byte under --no-timing.
"""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path
from typing import Any, Iterable

from .atomic import write_atomically, write_lines_atomically

IDENTITY = ("run_id", "case", "scenario", "method", "algorithm", "preset")
STATUS = ("seed", "status", "error")
STATISTICS = ("mean_dist", "rmse_dist", "max_dist", "mean_abs_dx", "mean_abs_dy",
              "mean_abs_dyaw_rad", "frac_below_thr", "n")
METRICS = (*STATISTICS, *(f"ac_{s}" for s in STATISTICS), "converged", "time_to_converge_s",
           "coverage", "unmatched", "missing_groundtruth", "kidnaps", "kidnaps_recovered")
COUNTS = ("scans", "updates", "reinitializations", "view_cells", "landmark_recognitions",
          "injections", "map_searches", "map_search_injections")
#: Measured, so they differ from run to run; --no-timing leaves them out.
COST = ("ms_per_update", "scans_per_s", "wall_s", "setup_s", "update_s", "task_s",
        "peak_rss_mb", "worker")


def metrics_from_evaluation(ev: dict) -> dict[str, Any]:
    """The flat metric columns of one `bioloc evaluate --json` report: the whole-run
    statistics, the same after convergence (ac_), convergence, coverage, and per kidnap
    its time (kidnapK_t) and recovery time (kidnapK_recovery_s, empty if never)."""
    row: dict[str, Any] = {}
    for s in STATISTICS:
        row[s] = ev["whole_run"][s]
        row[f"ac_{s}"] = ev["after_convergence"][s]
    conv = ev.get("convergence") or {}
    row["converged"] = 1 if conv.get("converged") else 0
    row["time_to_converge_s"] = conv.get("time_to_converge_s")
    for k in ("coverage", "unmatched", "missing_groundtruth"):
        row[k] = ev[k]
    kidnaps = ev.get("kidnaps") or []
    row["kidnaps"] = len(kidnaps)
    row["kidnaps_recovered"] = sum(1 for k in kidnaps if k.get("recovered"))
    for i, k in enumerate(kidnaps, 1):
        row[f"kidnap{i}_t"] = k["t"]
        row[f"kidnap{i}_recovery_s"] = k.get("recovery_time_s") if k.get("recovered") else None
    return row


def without_cost(row: dict) -> dict:
    """The row minus its measured columns."""
    return {k: v for k, v in row.items() if k not in COST}


def columns(rows: Iterable[dict], parameters: list[str]) -> list[str]:
    """The CSV header: identity, grid parameters (as named in the spec), seed and status,
    metrics, per-kidnap columns, counts, cost; only columns some row has, except the
    required ones."""
    rows = list(rows)
    present = set().union(*(r.keys() for r in rows)) if rows else set()
    kidnap_count = max([r.get("kidnaps") or 0 for r in rows] or [0])
    kidnap_cols = [c for i in range(1, kidnap_count + 1)
                   for c in (f"kidnap{i}_t", f"kidnap{i}_recovery_s")]
    cost = [c for c in COST if c in present]
    return [*IDENTITY, *parameters, *STATUS, *METRICS, *kidnap_cols, *COUNTS, *cost]


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, float):
        return "nan" if math.isnan(value) else repr(value)
    return str(value)


def write_table(directory: Path, rows: list[dict], parameters: list[str]) -> None:
    """runs.jsonl and runs.csv of `rows` (already in spec order), each atomically."""
    write_lines_atomically(directory / "runs.jsonl", (json.dumps(r) for r in rows))
    header = columns(rows, parameters)
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(header)
    for r in rows:
        w.writerow([_cell(r.get(c)) for c in header])
    write_atomically(directory / "runs.csv", out.getvalue())


def read_table(directory: Path):
    """runs.csv as a pandas DataFrame (for the report)."""
    import pandas as pd

    return pd.read_csv(Path(directory) / "runs.csv", keep_default_na=True)
