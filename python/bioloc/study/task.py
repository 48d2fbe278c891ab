"""One run as one Dask task: what a worker executes. It knows the library, not Dask.

The task gets plain data (paths, the method, the parameters, the seed), runs the
localizer through the Python module with one thread, writes the estimate as TUM and
scores that file, as `bioloc compare` does, and returns one table row. Anything the run
raises becomes a `failed` row with its one-line error, so a bad run never stops a study.
"""

from __future__ import annotations

import os
import resource
import shutil
import socket
import tempfile
import time
from collections import OrderedDict
from pathlib import Path

from .table import COUNTS, metrics_from_evaluation

_maps: "OrderedDict[str, object]" = OrderedDict()
_MAPS_KEPT = 4


def _map(path: Path, digest: str):
    import bioloc

    key = f"{digest}:{path}"
    if key in _maps:
        _maps.move_to_end(key)
    else:
        _maps[key] = bioloc.Map.load(path)
        while len(_maps) > _MAPS_KEPT:
            _maps.popitem(last=False)
    return _maps[key]


_verified: set[str] = set()

# The estimate is a scratch file, read back at once and deleted: in memory (tmpfs) when
# there is one, where the output module's fsync costs nothing.
_SCRATCH = "/dev/shm" if os.access("/dev/shm", os.W_OK) else None


def _shipped_case(digest: str, files: dict[str, bytes]) -> Path:
    """The worker's own copy of a case sent as bytes, written once per worker host and
    checked against the case's digest once per worker process (a copy left by anything
    else is replaced, never trusted)."""
    from .cases import case_digest

    base = Path(tempfile.gettempdir()) / f"bioloc-study-cases-{os.getuid()}"
    final = base / digest
    if digest in _verified:
        return final
    if final.is_dir():
        if case_digest({n: final / n for n in files if (final / n).is_file()}) == digest \
                and all((final / n).is_file() for n in files):
            _verified.add(digest)
            return final
        shutil.rmtree(final, ignore_errors=True)
    base.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{digest[:12]}-", dir=base))
    try:
        for name, data in files.items():
            (tmp / name).write_bytes(data)
        if case_digest({n: tmp / n for n in files}) != digest:
            raise RuntimeError(f"the case files shipped for {digest[:12]} do not match it")
        os.rename(tmp, final)
    except OSError:
        # Another worker on this host got there first; it checked its copy the same way.
        if not final.is_dir():
            raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    _verified.add(digest)
    return final


#: Longest error kept in a row; the table stays readable whatever an exception carries.
MAX_ERROR = 300


def one_line(error: BaseException) -> str:
    """An exception as one line: the library's own message, or its type and message."""
    import bioloc

    text = " ".join(str(error).split()) or type(error).__name__
    if not isinstance(error, (bioloc.InputError, bioloc.ConfigError)):
        text = f"{type(error).__name__}: {text}"
    return text if len(text) <= MAX_ERROR else text[: MAX_ERROR - 3] + "..."


def execute(task: dict, shipped: dict[str, bytes] | None = None) -> dict:
    """Run one planned run; returns its row (metrics and cost), or a failed row."""
    import bioloc

    start = time.perf_counter()
    row = dict(task["row"])
    case = task["case"]
    root = None
    try:
        root = _shipped_case(case["digest"], shipped) if shipped else Path(case["root"])
        files = {name: root / name for name in case["files"]} if shipped else {
            name: Path(p) for name, p in case["files"].items()}
        landmarks = files.get("landmarks.txt")
        with tempfile.TemporaryDirectory(prefix="bioloc-run-", dir=_SCRATCH) as tmp:
            # Score the estimate as `bioloc localize` writes it, as `bioloc compare` does.
            estimate = Path(tmp) / "estimate.tum"
            result = bioloc.run_localization(
                _map(files["map.yaml"], case["digest"]), files[case["log"]],
                method=task["algorithm"],
                initial_pose=case["initial_pose"], initial_sigma=case["initial_sigma"],
                landmarks=landmarks, config=task["config"] or None, preset=task["preset"],
                threads=1, seed=task["seed"], laser=case["laser"], estimate_path=estimate)
            ev = bioloc.evaluate(estimate, files["groundtruth.tum"], files["meta.json"],
                                 **task["evaluation"])
        row["status"] = "ok"
        row["error"] = None
        row.update(metrics_from_evaluation(ev))
        for k in COUNTS:
            row[k] = result[k]
        updates = result["updates"]
        row["ms_per_update"] = 1e3 * result["update_s"] / updates if updates else 0.0
        row["scans_per_s"] = result["scans"] / result["wall_s"] if result["wall_s"] > 0 else 0.0
        row["wall_s"] = result["wall_s"]
        row["setup_s"] = result["setup_s"]
        row["update_s"] = result["update_s"]
    except Exception as e:  # noqa: BLE001 - every failure becomes a row, by design
        row["status"] = "failed"
        # Name the case's own files, not this worker's copy of them.
        row["error"] = one_line(e).replace(str(root), case["root"]) if shipped and root \
            else one_line(e)
    row["task_s"] = time.perf_counter() - start
    # ru_maxrss is in KiB on Linux: the worker process's peak so far, this run included.
    row["peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    row["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    return row
