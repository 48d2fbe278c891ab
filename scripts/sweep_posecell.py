#!/usr/bin/env python3
"""Parameter sweep of the pose-cell localizer over bundled cases (docs/POSECELL_SWEEP.md).

For every combination of the parameter grid, every case and every mode (refined output
and raw packet centroid, i.e. `refinement: false`), runs

    bioloc localize --case CASE --method posecell --config COMBO.yaml --threads 1 \
        --summary-json S.json --output EST.tum
    bioloc evaluate --estimate EST.tum --groundtruth CASE/groundtruth.tum \
        --meta CASE/meta.json --json E.json

at most two processes at a time, and writes one CSV row per (combination, case, mode)
plus a Markdown table with one row per combination. Rows come in grid order, never in
completion order, so the same grid gives the same table (the ms/update column is a
measurement; --no-timing leaves it out for byte-identical tables).

Combinations:
  --set NAME=V          fixed override applied to every combination (repeatable)
  --grid NAME=V1,V2     full Cartesian product over every --grid parameter (repeatable)
  --vary NAME=V1,V2     one at a time: each value on top of the base (repeatable)
Without --grid and --vary the built-in coarse one-at-a-time grid (DEFAULT_VARY) runs.
The base combination (only the --set overrides) always comes first.

Score: for each target (case, mode, metric, limit) the ratio metric / limit; a
combination's score is its worst ratio (<= 1 means every target is met), so it is
judged on all cases and both modes at once rather than on one case. A run that fails or
loses the pose scores its ratio as it is (large), never silently.

Python 3 standard library only.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import csv
import hashlib
import itertools
import json
import math
import os
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

# The coarse one-at-a-time grid: the parameters DESIGN.md ("What a prototype taught us")
# names as the ones that matter, around the current defaults.
DEFAULT_VARY: dict[str, list[str]] = {
    "observation_gamma": ["3", "5", "10", "20", "30"],
    "excitation_sigma_xy": ["0.05", "0.1", "0.15", "0.2"],
    "excitation_sigma_theta": ["0.03", "0.06", "0.09", "0.12"],
    "inhibition_coefficient": ["0", "0.1", "0.3", "0.6"],
    "inhibition_sigma_xy": ["0.1", "0.2", "0.3"],
    "inhibition_sigma_theta": ["0.06", "0.12", "0.18"],
    "global_inhibition": ["0", "0.005", "0.02", "0.05", "0.1"],
    "cell_size_xy": ["0.05", "0.1", "0.15", "0.2"],
    "cell_size_theta": ["0.0436332313", "0.0610865238", "0.0872664626"],
    "max_beams": ["30", "60", "90", "180"],
    "field_sigma": ["0.05", "0.1", "0.2", "0.3"],
    "update_min_d": ["0", "0.1", "0.25"],
    "update_min_a": ["0", "0.1", "0.2"],
}

# The accuracy targets: (case, mode, metric of whole_run, limit).
DEFAULT_TARGETS: list[tuple[str, str, str, float]] = [
    ("sim-maze-tracking", "raw", "mean_dist", 0.032),
    ("sim-maze-tracking", "raw", "rmse_dist", 0.037),
    ("sim-maze-tracking", "refined", "mean_dist", 0.012),
    ("fr079-tracking", "raw", "mean_dist", 0.10),
    ("fr079-tracking", "refined", "mean_dist", 0.06),
]

DEFAULT_CASES = ["sim-maze-tracking", "fr079-tracking"]
MODES = ("refined", "raw")


@dataclass(frozen=True)
class Job:
    combo_index: int
    overrides: tuple[tuple[str, str], ...]
    case: str
    mode: str


@dataclass
class Result:
    ok: bool = False
    error: str = ""
    metrics: dict[str, float | None] = field(default_factory=dict)


def parse_assignment(text: str) -> tuple[str, list[str]]:
    if "=" not in text:
        raise argparse.ArgumentTypeError(f"expected NAME=V1,V2,... but got '{text}'")
    name, values = text.split("=", 1)
    items = [v.strip() for v in values.split(",") if v.strip()]
    if not name.strip() or not items:
        raise argparse.ArgumentTypeError(f"expected NAME=V1,V2,... but got '{text}'")
    return name.strip(), items


def parse_target(text: str) -> tuple[str, str, str, float]:
    try:
        lhs, limit = text.split("=", 1)
        case, mode, metric = lhs.split(":")
        return case, mode, metric, float(limit)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(
            f"expected CASE:MODE:METRIC=LIMIT but got '{text}'") from exc


def preset_values(bioloc: Path, preset: str) -> dict[str, str]:
    """The preset's pose-cell parameters, from `bioloc localize --dump-config`."""
    proc = subprocess.run([str(bioloc), "localize", "--method", "posecell", "--preset", preset,
                           "--dump-config"], capture_output=True, text=True, check=True)
    values: dict[str, str] = {}
    section = None
    for line in proc.stdout.splitlines():
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        if not line.startswith(" "):
            section = line.rstrip(":").strip()
        elif section == "posecell" and ":" in line:
            key, value = line.strip().split(":", 1)
            values[key.strip()] = value.strip()
    return values


def same_value(a: str, b: str) -> bool:
    try:
        return math.isclose(float(a), float(b), rel_tol=1e-9, abs_tol=1e-12)
    except ValueError:
        return a.strip().lower() == b.strip().lower()


def build_combinations(fixed: dict[str, str], grid: list[tuple[str, list[str]]],
                       vary: list[tuple[str, list[str]]],
                       preset: dict[str, str]) -> list[tuple[tuple[str, str], ...]]:
    """Base first, then the Cartesian grid, then the one-at-a-time variations. An override
    equal to the preset's value is dropped, so duplicates (e.g. a varied value equal to the
    base) are kept once, at their first position."""
    combos: list[dict[str, str]] = [dict(fixed)]
    if grid:
        names = [n for n, _ in grid]
        for values in itertools.product(*(v for _, v in grid)):
            c = dict(fixed)
            c.update(zip(names, values))
            combos.append(c)
    for name, values in vary:
        for v in values:
            c = dict(fixed)
            c[name] = v
            combos.append(c)
    seen: set[tuple[tuple[str, str], ...]] = set()
    unique = []
    for c in combos:
        key = tuple(sorted((k, v) for k, v in c.items()
                           if not (k in preset and same_value(preset[k], v))))
        if key not in seen:
            seen.add(key)
            unique.append(key)
    return unique


def yaml_for(overrides: tuple[tuple[str, str], ...], mode: str) -> str:
    lines = ["posecell:"]
    values = dict(overrides)
    if mode == "raw":
        values["refinement"] = "false"
    for name in sorted(values):
        lines.append(f"  {name}: {values[name]}")
    return "\n".join(lines) + "\n"


def case_dir(data_dir: Path, case: str) -> Path:
    p = Path(case)
    return p if p.is_dir() else data_dir / case


def run_job(job: Job, args: argparse.Namespace) -> Result:
    cdir = case_dir(args.data_dir, job.case)
    text = yaml_for(job.overrides, job.mode)
    tag = hashlib.sha1(
        (text + str(cdir) + args.preset).encode()).hexdigest()[:16]
    work = args.workdir / tag
    work.mkdir(parents=True, exist_ok=True)
    cfg = work / "config.yaml"
    cfg.write_text(text)
    est, summ, ev = work / "est.tum", work / "summary.json", work / "eval.json"
    localize = [str(args.bioloc), "localize", "--case", str(cdir), "--method", "posecell",
                "--preset", args.preset, "--config", str(cfg), "--threads", "1", "--quiet",
                "--summary-json", str(summ), "--output", str(est)]
    evaluate = [str(args.bioloc), "evaluate", "--estimate", str(est), "--groundtruth",
                str(cdir / "groundtruth.tum"), "--json", str(ev)]
    if (cdir / "meta.json").exists():
        evaluate += ["--meta", str(cdir / "meta.json")]
    result = Result()
    for cmd in (localize, evaluate):
        proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if proc.returncode != 0:
            result.error = (proc.stderr or proc.stdout).strip().splitlines()[-1:] or ["failed"]
            result.error = f"{cmd[1]}: {result.error[0]}"
            return result
    summary = json.loads(summ.read_text())
    evaluation = json.loads(ev.read_text())
    whole = evaluation["whole_run"]
    m: dict[str, float | None] = {
        "mean_dist": whole["mean_dist"],
        "rmse_dist": whole["rmse_dist"],
        "max_dist": whole["max_dist"],
        "mean_yaw_deg": math.degrees(whole["mean_abs_dyaw_rad"]),
        "frac_below_thr": whole["frac_below_thr"],
        "ms_per_update": summary["ms_per_update"],
        "reinitializations": summary["reinitializations"],
        "updates": summary["updates"],
        "update_s": summary["update_s"],
    }
    conv = evaluation.get("convergence") or {}
    m["converged"] = 1.0 if conv.get("converged") else 0.0
    m["time_to_converge_s"] = conv.get("time_to_converge_s")
    kidnaps = evaluation.get("kidnaps") or []
    m["kidnaps"] = float(len(kidnaps))
    m["kidnaps_recovered"] = float(sum(1 for k in kidnaps if k.get("recovered")))
    times = [k["recovery_time_s"] for k in kidnaps if k.get("recovered")]
    m["mean_recovery_s"] = sum(times) / len(times) if times else None
    result.ok = True
    result.metrics = m
    return result


def score(results: dict[tuple[str, str], Result],
          targets: list[tuple[str, str, str, float]]) -> float | None:
    ratios = []
    for case, mode, metric, limit in targets:
        r = results.get((case, mode))
        if r is None:
            continue
        if not r.ok or r.metrics.get(metric) is None:
            return math.inf
        ratios.append(float(r.metrics[metric]) / limit)  # type: ignore[arg-type]
    return max(ratios) if ratios else None


def fmt(v: float | None, digits: int = 4) -> str:
    if v is None:
        return "–"
    if math.isinf(v):
        return "inf"
    return f"{v:.{digits}f}"


def short_case(case: str) -> str:
    return Path(case).name


def describe(overrides: tuple[tuple[str, str], ...], fixed: dict[str, str]) -> str:
    changed = [f"{k}={v}" for k, v in overrides if fixed.get(k) != v]
    return ", ".join(changed) if changed else "(base)"


def write_outputs(args: argparse.Namespace, combos, fixed, results) -> None:
    csv_path, md_path = args.csv, args.markdown
    metric_names = ["mean_dist", "rmse_dist", "max_dist", "mean_yaw_deg", "frac_below_thr",
                    "ms_per_update", "updates", "update_s", "reinitializations", "converged", "time_to_converge_s",
                    "kidnaps", "kidnaps_recovered", "mean_recovery_s"]
    if not args.timing:
        metric_names.remove("ms_per_update")
        metric_names.remove("update_s")
    param_names = sorted({k for c in combos for k, _ in c})
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["combo", *param_names, "case", "mode", "ok", "error", *metric_names])
        for i, c in enumerate(combos):
            values = dict(c)
            for case in args.cases:
                for mode in args.modes:
                    r = results[(i, case, mode)]
                    w.writerow([i, *(values.get(p, "") for p in param_names), short_case(case),
                                mode, int(r.ok), r.error,
                                *("" if r.metrics.get(n) is None else repr(r.metrics[n])
                                  for n in metric_names)])

    header = ["#", "overrides"]
    for case in args.cases:
        for mode in args.modes:
            label = f"{short_case(case)} {'ref' if mode == 'refined' else 'raw'}"
            header += [f"{label} mean", f"{label} RMSE", f"{label} max"]
        if args.timing:
            header.append(f"{short_case(case)} ms/upd")
        header.append(f"{short_case(case)} extra")
    header.append("score")
    rows = []
    for i, c in enumerate(combos):
        row = [str(i), describe(c, fixed)]
        per_case = {}
        for case in args.cases:
            extra = ""
            for mode in args.modes:
                r = results[(i, case, mode)]
                per_case[(short_case(case), mode)] = r
                if r.ok:
                    row += [fmt(r.metrics["mean_dist"]), fmt(r.metrics["rmse_dist"]),
                            fmt(r.metrics["max_dist"], 3)]
                else:
                    row += ["fail", "fail", "fail"]
            first = results[(i, case, args.modes[0])]
            if args.timing:
                row.append(fmt(first.metrics.get("ms_per_update"), 3) if first.ok else "–")
            if first.ok:
                m = first.metrics
                bits = []
                if any(k.startswith("update_min") for k, _ in c):
                    # Gating skips scans, so the cost per scan is what compares.
                    bits.append(f"{int(m['updates'])} updates")
                if m.get("kidnaps"):
                    bits.append(f"kidnaps {int(m['kidnaps_recovered'])}/{int(m['kidnaps'])}"
                                f" rec {fmt(m.get('mean_recovery_s'), 1)} s")
                if not m.get("converged"):
                    bits.append("not converged")
                elif m.get("time_to_converge_s"):
                    bits.append(f"conv {fmt(m['time_to_converge_s'], 1)} s")
                if m.get("reinitializations"):
                    bits.append(f"reinit {int(m['reinitializations'])}")
                extra = "; ".join(bits)
            else:
                extra = first.error.replace("|", "/")
            row.append(extra)
        row.append(fmt(score(per_case, args.targets), 3))
        rows.append(row)
    with open(md_path, "w") as f:
        f.write("| " + " | ".join(header) + " |\n")
        f.write("|" + "---|" * len(header) + "\n")
        for row in rows:
            f.write("| " + " | ".join(row) + " |\n")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    here = Path(__file__).resolve().parent.parent
    ap.add_argument("bioloc", type=Path, help="path of the bioloc binary")
    ap.add_argument("--cases", nargs="+", default=DEFAULT_CASES,
                    help="case names under --data-dir, or case directories")
    ap.add_argument("--data-dir", type=Path, default=here / "data")
    ap.add_argument("--preset", default="default", help="pose-cell preset the grid starts from")
    ap.add_argument("--set", dest="fixed", action="append", default=[], type=parse_assignment,
                    metavar="NAME=V", help="override applied to every combination")
    ap.add_argument("--grid", action="append", default=[], type=parse_assignment,
                    metavar="NAME=V1,V2", help="Cartesian product over these values")
    ap.add_argument("--vary", action="append", default=[], type=parse_assignment,
                    metavar="NAME=V1,V2", help="one parameter at a time around the base")
    ap.add_argument("--modes", nargs="+", choices=MODES, default=list(MODES),
                    help="refined output, raw packet centroid (refinement: false), or both")
    ap.add_argument("--target", dest="targets", action="append", type=parse_target,
                    metavar="CASE:MODE:METRIC=LIMIT",
                    help="score targets (default: the issue's accuracy targets)")
    ap.add_argument("--jobs", type=int, default=2, help="parallel processes (at most 2)")
    ap.add_argument("--workdir", type=Path, default=Path("sweep-work"))
    ap.add_argument("--csv", type=Path, default=Path("sweep.csv"))
    ap.add_argument("--markdown", type=Path, default=Path("sweep.md"))
    ap.add_argument("--no-timing", dest="timing", action="store_false",
                    help="leave out ms/update so the table is byte-identical across runs")
    args = ap.parse_args()

    if not args.bioloc.exists():
        ap.error(f"no bioloc binary at {args.bioloc}")
    if not 1 <= args.jobs <= 2:
        ap.error("--jobs must be 1 or 2 (the machine has two cores)")
    for case in args.cases:
        d = case_dir(args.data_dir, case)
        if not (d / "groundtruth.tum").exists():
            ap.error(f"case {case}: no groundtruth.tum in {d}")
    if args.targets is None:
        args.targets = DEFAULT_TARGETS
    args.targets = [(short_case(c), m, k, v) for c, m, k, v in args.targets]
    args.modes = [m for m in MODES if m in args.modes]
    for single in args.fixed:
        if len(single[1]) != 1:
            ap.error(f"--set {single[0]} takes one value")
    fixed = {n: v[0] for n, v in args.fixed}
    vary = args.vary
    if not args.grid and not vary:
        vary = list(DEFAULT_VARY.items())
    preset = preset_values(args.bioloc, args.preset)
    for name, _ in [*args.fixed, *args.grid, *vary]:
        if name not in preset:
            ap.error(f"'{name}' is not a pose-cell parameter (see bioloc localize --dump-config)")
    combos = build_combinations(fixed, args.grid, vary, preset)
    args.workdir = args.workdir.resolve()

    jobs = [Job(i, c, case, mode) for i, c in enumerate(combos) for case in args.cases
            for mode in args.modes]
    print(f"{len(combos)} combinations x {len(args.cases)} cases x {len(args.modes)} modes"
          f" = {len(jobs)} runs, {args.jobs} at a time", file=sys.stderr)
    results: dict[tuple[int, str, str], Result] = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {pool.submit(run_job, j, args): j for j in jobs}
        for done, fut in enumerate(concurrent.futures.as_completed(futures), 1):
            j = futures[fut]
            r = fut.result()
            results[(j.combo_index, j.case, j.mode)] = r
            status = fmt(r.metrics.get("mean_dist")) if r.ok else r.error
            print(f"[{done}/{len(jobs)}] #{j.combo_index} {short_case(j.case)} {j.mode}: "
                  f"{status}", file=sys.stderr)
    write_outputs(args, combos, fixed, results)
    print(f"wrote {args.csv} and {args.markdown}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
