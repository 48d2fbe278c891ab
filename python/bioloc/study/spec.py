"""The study spec: one YAML file describing a whole comparison study (docs/STUDIES.md).

load_spec() reads and checks it completely, so that a bad spec is rejected before any
run starts, with one line naming the file and the key (`spec.yaml: grid.product.x: ...`).
"""

from __future__ import annotations

import glob as _glob
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

#: The --config sections each method reads; a grid key of another section leaves that
#: method's runs at their defaults.
METHOD_SECTIONS = {"posecell": ("posecell", "viewcells"), "mcl": ("mcl",)}

TOP_KEYS = ("name", "description", "cases", "methods", "grid", "seeds", "runs", "evaluation")
CASE_KEYS = ("path", "simulate", "convert", "name", "global", "landmarks", "landmarks_from",
             "laser")
SIMULATE_KEYS = ("world", "scenario", "seeds", "duration", "beams", "fov", "rate",
                 "range_max", "range_noise", "dropout", "odom_rate")
CONVERT_KEYS = ("radish", "kidnap", "kidnap_first", "kidnap_spacing", "resolution",
                "max_range", "source")
METHOD_KEYS = ("name", "method", "preset", "config")
GRID_KEYS = ("base", "product", "one_at_a_time")
EVALUATION_KEYS = ("tolerance", "threshold", "hold")
WORLDS = ("maze", "office", "hall")
SCENARIOS = ("tracking", "global", "kidnap")
LASERS = ("auto", "FLASER", "RLASER", "ROBOTLASER1")


class SpecError(ValueError):
    """A spec that cannot run: str() is one line `FILE: KEY: what is wrong`."""

    def __init__(self, file: Path | str, key: str, what: str):
        self.file, self.key, self.what = str(file), key, what
        super().__init__(f"{file}: {key}: {what}" if key else f"{file}: {what}")


@dataclass
class CaseEntry:
    """One item of `cases:` as written (a directory, a glob, or a generated case)."""

    index: int
    kind: str  # "path", "simulate" or "convert"
    paths: list[Path] = field(default_factory=list)  # kind "path": matched directories
    simulate: dict[str, Any] = field(default_factory=dict)
    convert: dict[str, Any] = field(default_factory=dict)
    name: str | None = None
    global_start: bool = False
    landmarks: bool | Path = True  # True: the case's own landmarks.txt; False: none
    landmarks_from: Path | dict[str, Any] | None = None
    laser: str = "auto"


@dataclass
class MethodEntry:
    """One item of `methods:`: the spec's name for it, the localizer, a preset, overrides."""

    name: str
    method: str
    preset: str = "default"
    config: dict[str, dict[str, Any]] = field(default_factory=dict)


@dataclass
class Grid:
    """The parameter grid: optional base setting, a Cartesian product, one-at-a-time values."""

    base: bool = False
    product: list[tuple[str, list[Any]]] = field(default_factory=list)
    one_at_a_time: list[tuple[str, list[Any]]] = field(default_factory=list)

    def parameters(self) -> list[str]:
        """Every grid key, in the order the spec names them (the table's columns)."""
        names: list[str] = []
        for key, _ in [*self.product, *self.one_at_a_time]:
            if key not in names:
                names.append(key)
        return names


@dataclass
class Spec:
    """A checked study spec."""

    path: Path
    name: str
    description: str
    cases: list[CaseEntry]
    methods: list[MethodEntry]
    grid: Grid
    seeds: list[int]
    evaluation: dict[str, float]
    text: str  # the spec file as read, kept beside the results


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that refuses a key given twice (PyYAML keeps the last one silently)."""


def _construct_mapping(loader: _UniqueKeyLoader, node: yaml.MappingNode, deep: bool = False):
    seen = set()
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=True)
        if key in seen:
            raise yaml.constructor.ConstructorError(
                None, None, f"key '{key}' given twice", key_node.start_mark)
        seen.add(key)
    return yaml.SafeLoader.construct_mapping(loader, node, deep)


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG,
                                 _construct_mapping)


_resolved: dict[str, str] = {}


def effective_config(config: dict | None, preset: str = "default") -> str:
    """bioloc.config_yaml(config, preset), memoized: the library checks a configuration
    by loading it from a file, so each distinct one is resolved once per process."""
    import json

    import bioloc

    key = json.dumps([config or None, preset], sort_keys=True)
    if key not in _resolved:
        _resolved[key] = bioloc.config_yaml(config or None, preset)
    return _resolved[key]


def _parameter_names() -> dict[str, set[str]]:
    defaults = yaml.safe_load(effective_config(None))
    return {section: set(values) for section, values in defaults.items()}


class _Checker:
    def __init__(self, path: Path):
        self.path = path
        self.root = path.parent

    def fail(self, key: str, what: str):
        raise SpecError(self.path, key, what)

    def mapping(self, value: Any, key: str, allowed: tuple[str, ...]) -> dict:
        if not isinstance(value, dict):
            self.fail(key, f"must be a mapping, not {type(value).__name__}")
        for k in value:
            if not isinstance(k, str) or k not in allowed:
                where = f"{key}.{k}" if key else str(k)
                self.fail(where, f"unknown key (expected one of: {', '.join(allowed)})")
        return value

    def integer(self, value: Any, key: str, low: int | None = None) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            self.fail(key, f"must be an integer, not {value!r}")
        if low is not None and value < low:
            self.fail(key, f"must be at least {low}, not {value}")
        return value

    def number(self, value: Any, key: str) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(key, f"must be a number, not {value!r}")
        return float(value)

    def string(self, value: Any, key: str, choices: tuple[str, ...] | None = None) -> str:
        if not isinstance(value, str) or not value:
            self.fail(key, f"must be a non-empty string, not {value!r}")
        if choices is not None and value not in choices:
            self.fail(key, f"'{value}' is not one of: {', '.join(choices)}")
        return value

    def flag(self, value: Any, key: str) -> bool:
        if not isinstance(value, bool):
            self.fail(key, f"must be true or false, not {value!r}")
        return value

    def resolve(self, text: str) -> Path:
        p = Path(text).expanduser()
        return p if p.is_absolute() else self.root / p

    def case_directory(self, path: Path, key: str) -> Path:
        if not path.is_dir():
            self.fail(key, f"no case directory {path}")
        for name in ("map.yaml", "groundtruth.tum", "meta.json"):
            if not (path / name).is_file():
                self.fail(key, f"{path} is not a case directory: no {name}")
        if not (path / "run.log").is_file() and not (path / "run.log.gz").is_file():
            self.fail(key, f"{path} is not a case directory: no run.log or run.log.gz")
        return path.resolve()


def _seeds(check: _Checker, value: Any, key: str) -> list[int]:
    if isinstance(value, int) and not isinstance(value, bool):
        return [check.integer(value, key, 0)]
    if not isinstance(value, list) or not value:
        check.fail(key, "must be a non-empty list of seeds")
    seeds = [check.integer(v, f"{key}[{i}]", 0) for i, v in enumerate(value)]
    if len(set(seeds)) != len(seeds):
        check.fail(key, "a seed is listed twice")
    return seeds


def _case(check: _Checker, raw: Any, index: int) -> CaseEntry:
    key = f"cases[{index}]"
    if isinstance(raw, str):
        raw = {"path": raw}
    raw = check.mapping(raw, key, CASE_KEYS)
    kinds = [k for k in ("path", "simulate", "convert") if k in raw]
    if len(kinds) != 1:
        check.fail(key, "needs exactly one of path, simulate, convert")
    entry = CaseEntry(index=index, kind=kinds[0])
    if entry.kind == "path":
        text = check.string(raw["path"], f"{key}.path")
        pattern = str(check.resolve(text))
        if _glob.has_magic(text):
            matches = sorted(Path(p) for p in _glob.glob(pattern) if Path(p).is_dir())
            if not matches:
                check.fail(f"{key}.path", f"the glob '{text}' matches no directory")
            entry.paths = [check.case_directory(p, f"{key}.path") for p in matches]
        else:
            entry.paths = [check.case_directory(Path(pattern), f"{key}.path")]
    elif entry.kind == "simulate":
        sim = check.mapping(raw["simulate"], f"{key}.simulate", SIMULATE_KEYS)
        k = f"{key}.simulate"
        out: dict[str, Any] = {
            "world": check.string(sim.get("world", "maze"), f"{k}.world", WORLDS),
            "scenario": check.string(sim.get("scenario", "tracking"), f"{k}.scenario",
                                     SCENARIOS),
            "seeds": _seeds(check, sim.get("seeds", [1]), f"{k}.seeds"),
        }
        for name in ("duration", "fov", "rate", "range_max", "range_noise", "dropout",
                     "odom_rate"):
            if name in sim:
                out[name] = check.number(sim[name], f"{k}.{name}")
        if "beams" in sim:
            out["beams"] = check.integer(sim["beams"], f"{k}.beams", 1)
        entry.simulate = out
    else:
        conv = check.mapping(raw["convert"], f"{key}.convert", CONVERT_KEYS)
        k = f"{key}.convert"
        if "radish" not in conv:
            check.fail(k, "needs radish: a corrected Radish CARMEN log")
        log = check.resolve(check.string(conv["radish"], f"{k}.radish"))
        if not log.is_file():
            check.fail(f"{k}.radish", f"no such log {log}")
        out = {"radish": log.resolve(),
               "kidnap": check.integer(conv.get("kidnap", 0), f"{k}.kidnap", 0)}
        for name in ("kidnap_first", "kidnap_spacing", "resolution", "max_range"):
            if name in conv:
                out[name] = check.number(conv[name], f"{k}.{name}")
        if "source" in conv:
            out["source"] = check.string(conv["source"], f"{k}.source")
        entry.convert = out
    if "name" in raw:
        entry.name = check.string(raw["name"], f"{key}.name")
        if "/" in entry.name or entry.name.startswith("."):
            check.fail(f"{key}.name", "must be a plain name (no '/', not starting with '.')")
        if entry.kind == "path" and len(entry.paths) > 1:
            check.fail(f"{key}.name", "a glob matching several cases cannot take one name")
        if entry.kind == "simulate" and len(entry.simulate["seeds"]) > 1:
            check.fail(f"{key}.name", "a simulate entry with several seeds cannot take one name")
    if "global" in raw:
        entry.global_start = check.flag(raw["global"], f"{key}.global")
    if "landmarks" in raw:
        v = raw["landmarks"]
        if isinstance(v, bool):
            entry.landmarks = v
        else:
            p = check.resolve(check.string(v, f"{key}.landmarks"))
            if not p.is_file():
                check.fail(f"{key}.landmarks", f"no such landmarks file {p}")
            entry.landmarks = p.resolve()
    if "landmarks_from" in raw:
        if "landmarks" in raw:
            check.fail(f"{key}.landmarks_from", "give landmarks or landmarks_from, not both")
        v = raw["landmarks_from"]
        if isinstance(v, dict):
            if entry.kind != "simulate":
                check.fail(f"{key}.landmarks_from",
                           "a mapping run {run_seed: N} needs a simulate case; give a case "
                           "directory otherwise")
            m = check.mapping(v, f"{key}.landmarks_from", ("run_seed", "duration"))
            if "run_seed" not in m:
                check.fail(f"{key}.landmarks_from", "needs run_seed")
            entry.landmarks_from = {
                "run_seed": check.integer(m["run_seed"], f"{key}.landmarks_from.run_seed", 0)}
            if "duration" in m:
                entry.landmarks_from["duration"] = check.number(
                    m["duration"], f"{key}.landmarks_from.duration")
        else:
            p = check.resolve(check.string(v, f"{key}.landmarks_from"))
            entry.landmarks_from = check.case_directory(p, f"{key}.landmarks_from")
    if "laser" in raw:
        entry.laser = check.string(raw["laser"], f"{key}.laser", LASERS)
    return entry


def _config_error(check: _Checker, key: str, error: Exception) -> None:
    # The library names the dict as `config` and the parameter; keep only what is wrong.
    what = str(error)
    if what.startswith("config:"):
        what = what.split(": ", 1)[1] if ": " in what else what
    check.fail(key, what)


def _method(check: _Checker, raw: Any, index: int, names: dict) -> MethodEntry:
    import bioloc

    key = f"methods[{index}]"
    raw = check.mapping(raw, key, METHOD_KEYS)
    if "method" not in raw:
        check.fail(key, "needs method: posecell or mcl")
    method = check.string(raw["method"], f"{key}.method", tuple(METHOD_SECTIONS))
    entry = MethodEntry(name=check.string(raw.get("name", method), f"{key}.name"),
                        method=method,
                        preset=check.string(raw.get("preset", "default"), f"{key}.preset"))
    config = raw.get("config", {})
    if isinstance(config, str):
        # A --config YAML file, as `bioloc localize --config` takes.
        file = check.resolve(config)
        try:
            config = yaml.load(file.read_text(), Loader=_UniqueKeyLoader) or {}
        except OSError as e:
            check.fail(f"{key}.config", f"cannot read {file} ({e.strerror})")
        except yaml.YAMLError as e:
            check.fail(f"{key}.config", f"{file}: not valid YAML ({getattr(e, 'problem', e)})")
    check.mapping(config, f"{key}.config", tuple(sorted(names)))
    for section, values in config.items():
        check.mapping(values, f"{key}.config.{section}", tuple(sorted(names[section])))
        entry.config[section] = dict(values)
    try:
        effective_config(None, entry.preset)
    except (bioloc.ConfigError, bioloc.InputError) as e:
        _config_error(check, f"{key}.preset", e)
    try:
        effective_config(entry.config, entry.preset)
    except (bioloc.ConfigError, bioloc.InputError) as e:
        _config_error(check, f"{key}.config", e)
    return entry


def _grid(check: _Checker, raw: Any, names: dict) -> Grid:
    import bioloc

    grid = Grid()
    raw = check.mapping(raw, "grid", GRID_KEYS)
    if "base" in raw:
        grid.base = check.flag(raw["base"], "grid.base")
    for part in ("product", "one_at_a_time"):
        if part not in raw:
            continue
        items = raw[part]
        if not isinstance(items, dict) or not items:
            check.fail(f"grid.{part}", "must be a mapping of section.key: [values]")
        for name, values in items.items():
            key = f"grid.{part}.{name}"
            section, _, param = str(name).partition(".")
            if section not in names or not param:
                check.fail(key, "a parameter is section.key with section one of: "
                           + ", ".join(sorted(names)))
            if param not in names[section]:
                check.fail(key, "unknown parameter (see bioloc localize --dump-config)")
            if not isinstance(values, list) or not values:
                check.fail(key, "must be a non-empty list of values")
            for i, v in enumerate(values):
                if isinstance(v, (dict, list)) or v is None:
                    check.fail(f"{key}[{i}]", f"must be a number, boolean or string, not {v!r}")
                try:
                    effective_config({section: {param: v}})
                except (bioloc.ConfigError, bioloc.InputError) as e:
                    _config_error(check, f"{key}[{i}]", e)
            if len({repr(v) for v in values}) != len(values):
                check.fail(key, "a value is listed twice")
            getattr(grid, part).append((name, list(values)))
    if not grid.product and not grid.one_at_a_time and not grid.base:
        check.fail("grid", "is empty: give product, one_at_a_time or base: true")
    return grid


def load_spec(path: Path | str) -> Spec:
    """Read and check the spec at `path`; raises SpecError (one line, file and key) for
    anything that would stop a run later: syntax, unknown keys, missing cases, unknown
    parameters or values out of range, methods or seeds given wrongly."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise SpecError(path, "", f"cannot read the spec ({e.strerror})") from None
    try:
        raw = yaml.load(text, Loader=_UniqueKeyLoader)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        line = f"{path}:{mark.line + 1}" if mark is not None else str(path)
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise SpecError(line, "", f"not valid YAML ({problem})") from None
    check = _Checker(path.resolve())
    check.path = path
    if raw is None:
        check.fail("", "the spec is empty")
    raw = check.mapping(raw, "", TOP_KEYS)
    for required in ("cases", "methods"):
        if required not in raw:
            check.fail(required, "is required")
    if "seeds" in raw and "runs" in raw:
        check.fail("runs", "give seeds or runs, not both")
    names = _parameter_names()

    cases_raw = raw["cases"]
    if not isinstance(cases_raw, list) or not cases_raw:
        check.fail("cases", "must be a non-empty list")
    cases = [_case(check, c, i) for i, c in enumerate(cases_raw)]

    methods_raw = raw["methods"]
    if not isinstance(methods_raw, list) or not methods_raw:
        check.fail("methods", "must be a non-empty list")
    methods = [_method(check, m, i, names) for i, m in enumerate(methods_raw)]
    seen: dict[str, int] = {}
    for i, m in enumerate(methods):
        if m.name in seen:
            check.fail(f"methods[{i}].name", f"'{m.name}' is also methods[{seen[m.name]}]")
        seen[m.name] = i

    grid = _grid(check, raw["grid"], names) if raw.get("grid") is not None else Grid(base=True)
    if "runs" in raw:
        # As `bioloc compare --runs K`: seeds 1..K.
        seeds = list(range(1, check.integer(raw["runs"], "runs", 1) + 1))
    else:
        seeds = _seeds(check, raw.get("seeds", [1]), "seeds")
    evaluation = {}
    if "evaluation" in raw:
        ev = check.mapping(raw["evaluation"], "evaluation", EVALUATION_KEYS)
        evaluation = {k: check.number(v, f"evaluation.{k}") for k, v in ev.items()}
    return Spec(path=path.resolve(), name=check.string(raw.get("name", path.stem), "name"),
                description=str(raw.get("description", "")), cases=cases, methods=methods,
                grid=grid, seeds=seeds, evaluation=evaluation, text=text)
