"""report.md and its PNG figures, from a study's runs.csv.

Sections: the runs and failures; per case and method the mean error with its spread
over seeds; accuracy against cost per update with the Pareto front marked (when the
table has its cost columns); the distributions of convergence and kidnap-recovery
times; and a table in the layout of the paper's Table I, aggregated over cases.
"""

from __future__ import annotations

import io
import math
from pathlib import Path

from .atomic import write_atomically
from .table import IDENTITY, read_table

FIGURES = ("errors.png", "pareto.png", "convergence.png", "recovery.png")


def _parameters(df) -> list[str]:
    """The grid parameter columns: those between the identity columns and the seed."""
    cols = list(df.columns)
    return cols[len(IDENTITY):cols.index("seed")]


def _label(row, parameters: list[str]) -> str:
    bits = [f"{p.split('.', 1)[1]}={_num(row[p])}" for p in parameters
            if isinstance(row[p], str) or not (isinstance(row[p], float) and math.isnan(row[p]))]
    return row["method"] + (" " + ", ".join(bits) if bits else "")


def _num(v) -> str:
    if isinstance(v, float) and v.is_integer():
        return str(int(v))
    return str(v)


def _fmt(v, digits: int = 4) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "–"
    return f"{v:.{digits}f}"


def _save(fig, path: Path) -> None:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight",
                metadata={"Software": None})  # no version stamp: same table, same bytes
    write_atomically(path, buf.getvalue())


def _pareto(points: list[tuple[float, float, str]]) -> list[tuple[float, float, str]]:
    """The points no other point beats on both cost and error (lower is better)."""
    front = []
    for x, y, name in sorted(points):
        if not front or y < front[-1][1]:
            front.append((x, y, name))
    return front


def write_report(directory: Path | str) -> Path:
    """Write DIRECTORY/report.md and its figures from DIRECTORY/runs.csv; returns the
    report's path. Raises OSError/ValueError naming the file when there is no table."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import yaml

    directory = Path(directory)
    if not (directory / "runs.csv").is_file():
        raise ValueError(f"{directory / 'runs.csv'}: no study table (run the study first)")
    df = read_table(directory)
    spec_file = directory / "spec.yaml"
    title = "study"
    if spec_file.is_file():
        title = (yaml.safe_load(spec_file.read_text()) or {}).get("name", title)
    parameters = _parameters(df)
    df["setting"] = [_label(r, parameters) for _, r in df.iterrows()]
    ok = df[df["status"] == "ok"].copy()
    failed = df[df["status"] != "ok"]
    timed = "ms_per_update" in df.columns
    md: list[str] = [f"# Study report: {title}", ""]
    md.append(f"{len(df)} runs: {len(ok)} ok, {len(failed)} failed; "
              f"{df['case'].nunique()} cases, {df['method'].nunique()} methods, "
              f"{df['setting'].nunique()} method settings, {df['seed'].nunique()} seeds. "
              "Errors in metres, whole run, unless said otherwise.")
    md.append("")
    if len(failed):
        md += ["## Failed runs", "", "| run_id | case | setting | seed | error |",
               "|---|---|---|---|---|"]
        for _, r in failed.iterrows():
            md.append(f"| {r['run_id']} | {r['case']} | {r['setting']} | {r['seed']} | "
                      f"{str(r['error']).replace('|', '/')} |")
        md.append("")

    # Per case and method: mean error with its spread over seeds.
    md += ["## Mean error per case and method", "",
           "Mean over seeds of each run's mean distance error, ± its standard deviation over "
           "seeds, and the RMSE likewise.", "",
           "| case | scenario | setting | runs | mean dist [m] | RMSE [m] | converged |",
           "|---|---|---|---|---|---|---|"]
    groups = ok.groupby(["case", "setting"], sort=False)
    for (case, setting), g in groups:
        md.append(f"| {case} | {g['scenario'].iloc[0]} | {setting} | {len(g)} | "
                  f"{_fmt(g['mean_dist'].mean())} ± {_fmt(g['mean_dist'].std(ddof=0))} | "
                  f"{_fmt(g['rmse_dist'].mean())} ± {_fmt(g['rmse_dist'].std(ddof=0))} | "
                  f"{int(g['converged'].sum())}/{len(g)} |")
    md.append("")
    cases = list(dict.fromkeys(ok["case"]))
    if cases:
        fig, axes = plt.subplots(len(cases), 1, figsize=(8, 2.2 + 0.25 * ok["setting"].nunique()
                                                         * len(cases)), squeeze=False)
        for ax, case in zip(axes[:, 0], cases):
            g = ok[ok["case"] == case].groupby("setting", sort=False)["mean_dist"]
            means, spread = g.mean(), g.std(ddof=0).fillna(0.0)
            # Points, not bars: on a log axis a bar's length would depend on where it starts.
            ax.errorbar(means.values, range(len(means)), xerr=spread.values, fmt="o",
                        color="tab:blue", capsize=3)
            ax.set_yticks(range(len(means)), means.index, fontsize=7)
            ax.invert_yaxis()
            ax.set_title(case, fontsize=9)
            ax.set_xscale("log")
            ax.set_xlabel("mean distance error [m] (mean ± sd over seeds)", fontsize=8)
        fig.tight_layout()
        _save(fig, directory / "errors.png")
        plt.close(fig)
        md += ["![mean error per case and method](errors.png)", ""]

    # Accuracy against cost per update, one point per method and setting.
    if timed and len(ok):
        agg = ok.groupby("setting", sort=False).agg(ms=("ms_per_update", "mean"),
                                                    err=("mean_dist", "mean"),
                                                    method=("method", "first"))
        points = [(r.ms, r.err, name) for name, r in agg.iterrows()]
        front = _pareto(points)
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for method, g in agg.groupby("method", sort=False):
            ax.scatter(g["ms"], g["err"], label=method, alpha=0.8)
        ax.plot([p[0] for p in front], [p[1] for p in front], "k--", lw=1,
                label="Pareto front")
        ax.scatter([p[0] for p in front], [p[1] for p in front], s=90, facecolors="none",
                   edgecolors="k")
        ax.set_xlabel("ms per update (mean over cases and seeds)")
        ax.set_ylabel("mean distance error [m]")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.legend(fontsize=8)
        fig.tight_layout()
        _save(fig, directory / "pareto.png")
        plt.close(fig)
        md += ["## Accuracy against cost", "",
               "One point per method and setting: mean error and mean ms per update over "
               "every case and seed. The Pareto front (no other setting is both cheaper and "
               "more accurate):", "", "| setting | ms/update | mean dist [m] |", "|---|---|---|"]
        md += [f"| {name} | {_fmt(x, 3)} | {_fmt(y)} |" for x, y, name in front]
        md += ["", "![accuracy against cost](pareto.png)", ""]

    # Distributions of convergence and kidnap-recovery times.
    md += ["## Convergence and kidnap recovery", ""]
    methods = list(dict.fromkeys(ok["method"]))
    conv = [ok[(ok["method"] == m) & (ok["converged"] == 1)]["time_to_converge_s"].dropna()
            for m in methods]
    recovery_cols = [c for c in ok.columns if c.startswith("kidnap") and
                     c.endswith("_recovery_s")]
    recov, missed = [], []
    for m in methods:
        g = ok[ok["method"] == m]
        values = [v for c in recovery_cols for v in g[c].dropna()]
        recov.append(values)
        missed.append(int(g["kidnaps"].sum()) - len(values))
    md += ["| method | runs | converged | convergence time [s] median (max) | kidnaps | "
           "recovered | recovery time [s] median (max) |", "|---|---|---|---|---|---|---|"]
    for m, c, r, miss in zip(methods, conv, recov, missed):
        g = ok[ok["method"] == m]
        md.append(f"| {m} | {len(g)} | {len(c)} | "
                  f"{_fmt(c.median() if len(c) else None, 2)} "
                  f"({_fmt(c.max() if len(c) else None, 2)}) | {int(g['kidnaps'].sum())} | "
                  f"{len(r)} | {_fmt(sorted(r)[len(r) // 2] if r else None, 2)} "
                  f"({_fmt(max(r) if r else None, 2)}) |")
    md.append("")
    for name, data, what in (("convergence.png", conv, "time to converge [s]"),
                             ("recovery.png", [list(r) for r in recov],
                              "kidnap recovery time [s]")):
        if not any(len(d) for d in data):
            continue
        fig, ax = plt.subplots(figsize=(7, 3.5))
        ax.boxplot([list(d) if len(d) else [math.nan] for d in data], vert=False)
        ax.set_yticks(range(1, len(methods) + 1), methods)
        ax.set_xlabel(what)
        fig.tight_layout()
        _save(fig, directory / name)
        plt.close(fig)
        md += [f"![{what}]({name})", ""]

    # A grid: its settings side by side, one row each, every case and method a column.
    if parameters and len(ok):
        ok["params"] = [_label(r, parameters).split(" ", 1)[1] if " " in _label(r, parameters)
                        else "(defaults)" for _, r in ok.iterrows()]
        pairs = list(dict.fromkeys(zip(ok["case"], ok["method"])))
        head = "| setting | " + " | ".join(f"{c} {m}" for c, m in pairs) + " |"
        if timed:
            head += " " + " | ".join(f"{c} ms/upd" for c in cases) + " |"
        md += ["## Settings side by side", "",
               "Mean distance error [m] (mean over seeds) of each grid setting, per case and "
               "method" + (", and the mean ms per update per case" if timed else "") + ".", "",
               head, "|" + "---|" * (head.count("|") - 1)]
        for params, g in ok.groupby("params", sort=False):
            cells = []
            for c, m in pairs:
                v = g[(g["case"] == c) & (g["method"] == m)]["mean_dist"]
                cells.append(_fmt(v.mean()) if len(v) else "–")
            if timed:
                cells += [_fmt(g[g["case"] == c]["ms_per_update"].mean(), 3) for c in cases]
            md.append(f"| {params} | " + " | ".join(cells) + " |")
        md.append("")

    # The paper's Table I layout, aggregated over cases.
    md += ["## Table I layout, over all cases", "",
           "Mean over every run (all cases and seeds) of each run's whole-run statistics; "
           "Max is the largest error of any run; <thr the share of poses within the "
           "evaluator's threshold.", ""]
    head = "| method | X [m] | Y [m] | Dist [m] | RMSE [m] | Yaw [deg] | Max [m] | <thr |"
    rule = "|---|---|---|---|---|---|---|---|"
    if timed:
        head += " ms/update | scans/s |"
        rule += "---|---|"
    md += [head, rule]
    for setting, g in ok.groupby("setting", sort=False):
        line = (f"| {setting} | {_fmt(g['mean_abs_dx'].mean())} | "
                f"{_fmt(g['mean_abs_dy'].mean())} | {_fmt(g['mean_dist'].mean())} | "
                f"{_fmt(g['rmse_dist'].mean())} | "
                f"{_fmt(math.degrees(g['mean_abs_dyaw_rad'].mean()), 3)} | "
                f"{_fmt(g['max_dist'].max(), 3)} | {100 * g['frac_below_thr'].mean():.1f}% |")
        if timed:
            line += (f" {_fmt(g['ms_per_update'].mean(), 3)} | "
                     f"{g['scans_per_s'].mean():.0f} |")
        md.append(line)
    md.append("")
    path = directory / "report.md"
    write_atomically(path, "\n".join(md))
    return path


__all__ = ["FIGURES", "write_report"]
