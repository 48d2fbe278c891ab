"""From the spec's `cases:` to concrete case directories, each with what a run needs.

Bundled or user cases are used in place. Generated ones (`simulate:`, `convert:`, the
mapping runs of `landmarks_from:`) are made once by the bioloc command-line tool into
OUTPUT/cases/ and reused by every later study writing there: their directory name holds a
hash of what made them, and each appears by an atomic rename, whole or not at all.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from .spec import CaseEntry, Spec, SpecError

CASE_FILES = ("map.yaml", "groundtruth.tum", "meta.json")


@dataclass(frozen=True)
class Case:
    """One case directory as the runs see it (the `bioloc localize --case` inputs)."""

    name: str
    root: Path
    scenario: str  # the meta's scenario, or "global" when the spec forces a global start
    global_start: bool
    initial_pose: tuple[float, float, float] | None
    initial_sigma: tuple[float, float]
    kidnaps: int
    log: Path
    landmarks: Path | None
    laser: str
    digest: str  # sha256 of every input file's content (see case_digest)

    def files(self) -> dict[str, Path]:
        """The files a worker needs, by the name they have in the case directory (the
        landmarks as landmarks.txt)."""
        out = {name: self.root / name for name in CASE_FILES}
        out[self.log.name] = self.log
        image = map_image(self.root / "map.yaml")
        out[image.name] = image
        if self.landmarks is not None:
            out["landmarks.txt"] = self.landmarks
        return out


def expected_cost(case: Case) -> int:
    """A run's length, up to a factor, before it runs: the bytes of the case's log, as
    uncompressed. A gzip file's last 4 bytes hold that size modulo 2^32 (RFC 1952)."""
    size = case.log.stat().st_size
    if case.log.suffix != ".gz" or size < 18:
        return size
    with case.log.open("rb") as f:
        f.seek(-4, os.SEEK_END)
        return int.from_bytes(f.read(4), "little")


def map_image(map_yaml: Path) -> Path:
    """The image file a ROS map YAML names (relative to the YAML)."""
    import yaml

    with open(map_yaml) as f:
        image = (yaml.safe_load(f) or {}).get("image", "map.pgm")
    p = Path(image)
    return p if p.is_absolute() else map_yaml.parent / p


def _hash_file(h, path: Path) -> None:
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    h.update(b"\0")


_digests: dict[tuple, str] = {}


def case_digest(files: dict[str, Path]) -> str:
    """sha256 over the names and bytes of a case's files: two cases with the same content
    give the same run ids wherever they live. Cached per (path, size, mtime)."""
    key = tuple((n, str(p), p.stat().st_size, p.stat().st_mtime_ns)
                for n, p in sorted(files.items()))
    if key not in _digests:
        h = hashlib.sha256()
        for name, path in sorted(files.items()):
            h.update(name.encode() + b"\0")
            _hash_file(h, path)
        _digests[key] = h.hexdigest()
    return _digests[key]


def find_cli() -> Path | None:
    """The bioloc command-line tool: $BIOLOC_CLI, else the one built or installed beside
    this package (<build>/apps/bioloc, <prefix>/bin/bioloc), else bioloc on the PATH."""
    env = os.environ.get("BIOLOC_CLI")
    if env:
        return Path(env)
    package = Path(__file__).resolve().parent.parent  # .../bioloc
    candidates = [package.parent.parent / "apps" / "bioloc"]  # <build>/python/bioloc
    if len(package.parents) > 3:  # <prefix>/lib/python3/dist-packages/bioloc
        candidates.append(package.parents[3] / "bin" / "bioloc")
    for candidate in candidates:
        if os.access(candidate, os.X_OK):
            return candidate
    found = shutil.which("bioloc")
    return Path(found) if found else None


class CasePreparationError(RuntimeError):
    """A generated case could not be made: one line naming the spec key and the tool's
    own error."""


def _run_cli(cli: Path, args: list[str], key: str) -> None:
    proc = subprocess.run([str(cli), *args], capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        lines = (proc.stderr or proc.stdout).strip().splitlines()
        raise CasePreparationError(f"{key}: bioloc {args[0]} failed: "
                                   f"{lines[-1] if lines else f'exit code {proc.returncode}'}")


def _generated(cache: Path, label: str, recipe: dict, make) -> Path:
    """The directory `make(tmp_dir)` fills, cached under cache/ by a hash of `recipe`."""
    tag = hashlib.sha256(json.dumps(recipe, sort_keys=True, default=str).encode()).hexdigest()
    final = cache / f"{label}-{tag[:12]}"
    if final.is_dir():
        return final
    cache.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{label}-", dir=cache))
    try:
        make(tmp / "case")
        os.replace(tmp / "case", final)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return final


_SIM_FLAGS = {"duration": "--duration", "beams": "--beams", "fov": "--fov", "rate": "--rate",
              "range_max": "--range-max", "range_noise": "--range-noise",
              "dropout": "--dropout", "odom_rate": "--odom-rate"}


def _simulate(cli: Path, cache: Path, sim: dict, seed: int, key: str,
              run_seed: int | None = None, duration: float | None = None) -> Path:
    args = ["simulate", "--world", sim["world"], "--scenario", sim["scenario"], "--seed",
            str(seed), "--quiet"]
    for name, flag in _SIM_FLAGS.items():
        value = duration if name == "duration" and duration is not None else sim.get(name)
        if value is not None:
            args += [flag, str(value)]
    if run_seed is not None:
        args += ["--run-seed", str(run_seed)]
    label = f"sim-{sim['world']}-{sim['scenario']}-s{seed}" + (
        f"-r{run_seed}" if run_seed is not None else "")
    recipe = {"args": args, "version": _cli_version(cli)}
    return _generated(cache, label, recipe,
                      lambda out: _run_cli(cli, [*args, "--output", str(out)], key))


def _convert(cli: Path, cache: Path, conv: dict, key: str) -> Path:
    args = ["convert", "radish", str(conv["radish"]), "--kidnap", str(conv["kidnap"])]
    for name in ("kidnap_first", "kidnap_spacing", "resolution", "max_range", "source"):
        if name in conv:
            args += ["--" + name.replace("_", "-"), str(conv[name])]
    stem = Path(conv["radish"]).name.split(".")[0]
    label = stem + (f"-kidnap{conv['kidnap']}" if conv["kidnap"] else "")
    with open(conv["radish"], "rb") as f:
        content = hashlib.sha256(f.read()).hexdigest()
    recipe = {"args": args, "log": content, "version": _cli_version(cli)}
    return _generated(cache, label, recipe,
                      lambda out: _run_cli(cli, ["convert", "radish", str(conv["radish"]),
                                                 "--output", str(out), *args[3:]], key))


def _mapping_landmarks(cli: Path, cache: Path, source: Path, key: str) -> Path:
    """landmarks.txt of a `bioloc map` pass over `source` with its ground-truth poses."""
    log = _log_of(source)
    files = {"log": log, "groundtruth.tum": source / "groundtruth.tum"}
    recipe = {"map_of": case_digest(files), "version": _cli_version(cli)}
    out = _generated(cache, f"landmarks-{source.name}", recipe,
                     lambda out: _run_cli(cli, ["map", "--log", str(log), "--poses",
                                                str(source / "groundtruth.tum"),
                                                "--output", str(out)], key))
    return out / "landmarks.txt"


_versions: dict[str, str] = {}


def _cli_version(cli: Path) -> str:
    if str(cli) not in _versions:
        proc = subprocess.run([str(cli), "--version"], capture_output=True, text=True)
        _versions[str(cli)] = proc.stdout.strip()
    return _versions[str(cli)]


def _log_of(root: Path) -> Path:
    return root / "run.log" if (root / "run.log").is_file() else root / "run.log.gz"


def _case(entry: CaseEntry, root: Path, name: str, landmarks: Path | None) -> Case:
    meta = json.loads((root / "meta.json").read_text())
    pose = meta.get("initial_pose")
    sigma = meta.get("initial_sigma") or (0.3, 0.2)
    if entry.landmarks is True and landmarks is None and (root / "landmarks.txt").is_file():
        landmarks = root / "landmarks.txt"
    case = Case(name=name, root=root,
                scenario="global" if entry.global_start else meta.get("scenario", "tracking"),
                global_start=entry.global_start,
                initial_pose=None if entry.global_start or pose is None else tuple(pose),
                initial_sigma=tuple(sigma), kidnaps=len(meta.get("kidnaps") or []),
                log=_log_of(root), landmarks=landmarks, laser=entry.laser, digest="")
    return Case(**{**case.__dict__, "digest": case_digest(case.files())})


def needs_cli(spec: Spec) -> bool:
    """Whether preparing the spec's cases runs the bioloc command-line tool."""
    return any(e.kind != "path" or e.landmarks_from is not None for e in spec.cases)


def prepare_cases(spec: Spec, cache: Path, cli: Path | None = None) -> list[Case]:
    """The spec's cases in spec order (globs sorted), generating the ones it describes
    into `cache`. Raises SpecError for two cases with the same name and
    CasePreparationError when the tool fails."""
    if needs_cli(spec):
        cli = cli or find_cli()
        if cli is None or not os.access(cli, os.X_OK):
            raise SpecError(spec.path, "cases", "generated cases need the bioloc tool: set "
                            "BIOLOC_CLI or put bioloc on the PATH")
    cases: list[Case] = []
    names: dict[str, int] = {}
    for entry in spec.cases:
        key = f"cases[{entry.index}]"
        made: list[tuple[Path, str, Path | None]] = []  # root, name, landmarks
        if entry.kind == "path":
            for p in entry.paths:
                made.append((p, p.name + ("-global" if entry.global_start else ""), None))
        elif entry.kind == "simulate":
            sim = entry.simulate
            for seed in sim["seeds"]:
                root = _simulate(cli, cache, sim, seed, f"{key}.simulate")
                marks = None
                if isinstance(entry.landmarks_from, dict):
                    # Once per world: a second run through the same building, mapped.
                    src = _simulate(cli, cache, {**sim, "scenario": "tracking"}, seed,
                                    f"{key}.landmarks_from",
                                    run_seed=entry.landmarks_from["run_seed"],
                                    duration=entry.landmarks_from.get("duration"))
                    marks = _mapping_landmarks(cli, cache, src, f"{key}.landmarks_from")
                name = f"sim-{sim['world']}-{sim['scenario']}-s{seed}"
                made.append((root, name + ("-global" if entry.global_start else ""), marks))
        else:
            root = _convert(cli, cache, entry.convert, f"{key}.convert")
            made.append((root, root.name.rsplit("-", 1)[0], None))
        for root, name, marks in made:
            if isinstance(entry.landmarks_from, Path):
                marks = _mapping_landmarks(cli, cache, entry.landmarks_from,
                                           f"{key}.landmarks_from")
            elif isinstance(entry.landmarks, Path):
                marks = entry.landmarks
            if entry.name:
                name = entry.name
            if name in names:
                raise SpecError(spec.path, f"{key}.name",
                                f"case name '{name}' is also used by cases[{names[name]}]; "
                                "give one of them a name")
            names[name] = entry.index
            cases.append(_case(entry, root, name, marks))
    return cases
