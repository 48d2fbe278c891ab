#!/usr/bin/env python3
"""Measure how localization cost grows with the free area of the map (docs/PERFORMANCE.md).

Usage: measure_scaling.py OUT_DIR [--bioloc PATH] [--areas 100,1000,10000,100000]
                          [--particles 1000,4000,16000,64000,256000,1024000,4096000]
                          [--max-rss-mb 4000] [--max-seconds 180] [--threads 1] [--seed 1]
                          [--duration 600]

For each free area it simulates a campus (`bioloc simulate --world campus`, a tracking and
a global case of one run) and localizes on it:
  posecell tracking  from the case's initial pose
  posecell global    without one (every free cell active at the start)
  mcl tracking       from the initial pose
  mcl global         with max_particles from --particles, smallest first, until a run
                     converges (`bioloc evaluate`: the error stays under 0.2 m for 5 s);
                     a larger area starts at the count the smaller one needed
Each run is watched: one whose resident memory passes --max-rss-mb or whose wall time
passes --max-seconds is killed and recorded as such, and the same series is then skipped on
larger areas (so is a run whose memory, extrapolated in proportion to the area from the
last one measured, would pass twice the limit). Every skip says why.

Writes into OUT_DIR: scaling.csv (one row per run or skip), commands.txt (every command,
in order), load.txt (the load average before and after), cases/ and runs/. Plot with
scripts/plot_scaling.py OUT_DIR/scaling.csv OUT.png. Child processes get argument vectors,
never shell strings. Peak RSS is /usr/bin/time's %M.
"""
import argparse
import csv
import json
import os
import shlex
import signal
import subprocess
import sys
import time

COLUMNS = [
    "free_area_m2", "map_cells", "scans", "method", "start", "particles", "status", "wall_s",
    "setup_s", "ms_per_update", "peak_rss_mb", "converged", "time_to_converge_s", "rmse_m",
    "mean_error_m",
]

# The campus run every area gets: outdoors, a 20 m LiDAR, a fast robot (docs/SIMULATOR.md).
SIMULATE_OPTIONS = ["--map-resolution", "0.1", "--gzip-log", "--rate", "5", "--beams", "180",
                    "--range-max", "20", "--cruise-speed", "0.5,1.5"]


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("out_dir", help="directory for the CSV, the cases and the runs")
    p.add_argument("--bioloc", default=os.path.join(os.path.dirname(__file__), "..", "build",
                                                    "apps", "bioloc"))
    p.add_argument("--areas", default="100,1000,10000,100000", help="free areas, m2")
    p.add_argument("--particles", default="1000,4000,16000,64000,256000,1024000,4096000",
                   help="max_particles tried for an MCL global start, smallest first")
    p.add_argument("--max-rss-mb", type=float, default=4000.0)
    p.add_argument("--max-seconds", type=float, default=180.0)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--duration", type=float, default=600.0, help="simulated seconds per case")
    return p.parse_args(argv)


class Recorder:
    """The CSV and the command list, written as the runs go (a killed script keeps them)."""

    def __init__(self, out_dir):
        self.csv_file = open(os.path.join(out_dir, "scaling.csv"), "w", newline="")
        self.writer = csv.DictWriter(self.csv_file, fieldnames=COLUMNS)
        self.writer.writeheader()
        self.commands = open(os.path.join(out_dir, "commands.txt"), "w")

    def command(self, argv):
        self.commands.write(" ".join(shlex.quote(a) for a in argv) + "\n")
        self.commands.flush()

    def row(self, **fields):
        self.writer.writerow({c: fields.get(c, "") for c in COLUMNS})
        self.csv_file.flush()


def child_pids(pid):
    try:
        with open(f"/proc/{pid}/task/{pid}/children") as f:
            return [int(p) for p in f.read().split()]
    except OSError:
        return []


def rss_mb(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return 0.0


def run_watched(argv, name, limits, recorder):
    """Runs argv under /usr/bin/time, its output to runs/NAME.out; returns (status, wall_s,
    peak_rss_mb)."""
    runs = os.path.join(limits.out_dir, "runs")
    rss_path = os.path.join(runs, name + "-rss.txt")
    timed = ["/usr/bin/time", "-f", "%M", "-o", rss_path] + argv
    recorder.command(argv)
    with open(os.path.join(runs, name + ".out"), "w+") as out:
        start = time.monotonic()
        proc = subprocess.Popen(timed, stdout=out, stderr=subprocess.STDOUT)
        status = watch(proc, start, limits)
        wall = time.monotonic() - start
        out.seek(0)
        output = out.read()
    peak = 0.0
    try:
        with open(rss_path) as f:
            lines = [line for line in f.read().split() if line.isdigit()]
            peak = int(lines[-1]) / 1024.0 if lines else 0.0
    except OSError:
        pass
    if status == "ok" and proc.returncode != 0:
        last = output.strip().splitlines()[-1] if output.strip() else ""
        status = f"failed: exit {proc.returncode}: {last[:120]}"
    return status, wall, peak


def watch(proc, start, limits):
    """Waits for proc; kills its child (bioloc under /usr/bin/time) at a limit."""
    status = "ok"
    while True:
        try:
            proc.wait(timeout=0.05)
            return status
        except subprocess.TimeoutExpired:
            pass
        elapsed = time.monotonic() - start
        children = child_pids(proc.pid)
        over_rss = any(rss_mb(c) > limits.max_rss_mb for c in children)
        if over_rss or elapsed > limits.max_seconds:
            status = (f"killed: RSS over {limits.max_rss_mb:.0f} MB" if over_rss
                      else f"killed: over {limits.max_seconds:.0f} s")
            for c in children:
                try:
                    os.kill(c, signal.SIGKILL)
                except ProcessLookupError:
                    pass


def simulate(args, area, scenario, recorder):
    case = os.path.join(args.out_dir, "cases", f"campus-{int(area)}-{scenario}")
    argv = [args.bioloc, "simulate", "--world", "campus", "--free-area", str(area),
            "--scenario", scenario, "--seed", str(args.seed), "--duration", str(args.duration),
            "--output", case, "--force", "--quiet"] + SIMULATE_OPTIONS
    recorder.command(argv)
    subprocess.run(argv, check=True, stdout=subprocess.DEVNULL)
    return case


def map_cells(case):
    with open(os.path.join(case, "map.pgm"), "rb") as f:
        f.readline()
        width, height = (int(v) for v in f.readline().split())
    return width * height


def evaluate(args, case, estimate, name, recorder):
    result = os.path.join(args.out_dir, "runs", name + "-evaluate.json")
    argv = [args.bioloc, "evaluate", "--estimate", estimate, "--groundtruth",
            os.path.join(case, "groundtruth.tum"), "--meta", os.path.join(case, "meta.json"),
            "--json", result]
    recorder.command(argv)
    subprocess.run(argv, check=True, stdout=subprocess.DEVNULL)
    with open(result) as f:
        return json.load(f)


def mcl_config(args, particles):
    path = os.path.join(args.out_dir, "runs", f"mcl-{particles}.yaml")
    with open(path, "w") as f:
        f.write(f"mcl:\n  min_particles: {min(500, particles)}\n  max_particles: {particles}\n")
    return path


def localize(args, area, case, method, start, particles, recorder):
    """One localize run and its evaluation, as a CSV row's fields."""
    name = f"campus-{int(area)}-{method}-{start}" + (f"-{particles}" if particles else "")
    runs = os.path.join(args.out_dir, "runs")
    estimate = os.path.join(runs, name + ".tum")
    summary = os.path.join(runs, name + "-summary.json")
    argv = [args.bioloc, "localize", "--case", case, "--method", method, "--output", estimate,
            "--summary-json", summary, "--threads", str(args.threads), "--quiet"]
    if particles:
        argv += ["--config", mcl_config(args, particles)]
    status, wall, peak = run_watched(argv, name, args, recorder)
    row = dict(method=method, start=start, particles=particles or "", status=status,
               wall_s=f"{wall:.2f}", peak_rss_mb=f"{peak:.0f}")
    if status != "ok":
        return row
    with open(summary) as f:
        s = json.load(f)
    ev = evaluate(args, case, estimate, name, recorder)
    conv = ev.get("convergence") or {}
    # Errors after convergence only mean something for a run that converged.
    after = (ev.get("after_convergence") or {}) if conv.get("converged") else {}
    row.update(setup_s=f"{s['setup_s']:.3f}", ms_per_update=f"{s['ms_per_update']:.3f}",
               converged=str(bool(conv.get("converged"))).lower(),
               time_to_converge_s=conv.get("time_to_converge_s", ""),
               rmse_m=f"{after['rmse_dist']:.3f}" if "rmse_dist" in after else "",
               mean_error_m=f"{after['mean_dist']:.3f}" if "mean_dist" in after else "")
    return row


class Series:
    """What one method and start did on the smaller areas: whether to skip the next."""

    def __init__(self):
        self.stopped = None  # why the larger areas are skipped
        self.last = None  # (area, peak MB) of the last run that finished

    def skip_reason(self, area, max_rss_mb):
        if self.stopped:
            return self.stopped
        if self.last:
            predicted = self.last[1] * area / self.last[0]
            if predicted > 2.0 * max_rss_mb:
                return (f"skipped: {predicted:.0f} MB predicted from {self.last[1]:.0f} MB at "
                        f"{self.last[0]:.0f} m2 (limit {max_rss_mb:.0f} MB)")
        return None

    def record(self, area, row):
        if row["status"] == "ok":
            self.last = (area, float(row["peak_rss_mb"]))
        elif row["status"].startswith("killed"):
            self.stopped = f"skipped: {row['status']} at {area:.0f} m2"


def measure_area(args, area, series, first_particles, recorder):
    track = simulate(args, area, "tracking", recorder)
    glob = simulate(args, area, "global", recorder)
    common = dict(free_area_m2=area, map_cells=map_cells(track),
                  scans=int(round(args.duration * 5)) + 1)
    for method, start, case in (("posecell", "tracking", track), ("posecell", "global", glob),
                                ("mcl", "tracking", track)):
        key = (method, start)
        reason = series[key].skip_reason(area, args.max_rss_mb)
        if reason:
            recorder.row(**common, method=method, start=start, status=reason)
            continue
        row = localize(args, area, case, method, start, None, recorder)
        series[key].record(area, row)
        recorder.row(**common, **row)
    # MCL from anywhere: the fewest particles (of the ladder) that converge.
    ladder = [n for n in args.particle_ladder if n >= first_particles]
    key = ("mcl", "global")
    for particles in ladder:
        reason = series[key].skip_reason(area, args.max_rss_mb)
        if reason:
            recorder.row(**common, method="mcl", start="global", particles=particles,
                         status=reason)
            return first_particles
        row = localize(args, area, glob, "mcl", "global", particles, recorder)
        series[key].record(area, row)
        recorder.row(**common, **row)
        if row.get("converged") == "true":
            return particles
        if series[key].stopped:  # killed: more particles would not fit either
            return first_particles
    recorder.row(**common, method="mcl", start="global", status="not converged with any of "
                 + ",".join(str(n) for n in ladder) + " particles")
    return first_particles


def main(argv):
    args = parse_args(argv)
    args.bioloc = os.path.abspath(args.bioloc)
    args.particle_ladder = [int(v) for v in args.particles.split(",")]
    areas = [float(v) for v in args.areas.split(",")]
    for sub in ("cases", "runs"):
        os.makedirs(os.path.join(args.out_dir, sub), exist_ok=True)
    recorder = Recorder(args.out_dir)
    with open(os.path.join(args.out_dir, "load.txt"), "w") as load:
        load.write("before: %.2f %.2f %.2f\n" % os.getloadavg())
        series = {k: Series() for k in (("posecell", "tracking"), ("posecell", "global"),
                                         ("mcl", "tracking"), ("mcl", "global"))}
        first_particles = args.particle_ladder[0]
        for area in areas:
            print(f"free area {area:.0f} m2 ...", flush=True)
            first_particles = measure_area(args, area, series, first_particles, recorder)
        load.write("after: %.2f %.2f %.2f\n" % os.getloadavg())
    print("wrote " + os.path.join(args.out_dir, "scaling.csv"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
