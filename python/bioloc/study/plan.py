"""The plan: the spec expanded into runs, in spec order, each with its run id.

Order: case (as listed, globs sorted), then method (as listed), then setting (base,
the product in row-major order, then the one-at-a-time values), then seed. A grid key
in a section the method does not read is dropped from that method's settings, and
settings that become equal are kept once, so such a method runs at its defaults once
per seed.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Any

from .cases import Case
from .run_id import run_id
from .spec import METHOD_SECTIONS, MethodEntry, Spec, effective_config


@dataclass(frozen=True)
class PlannedRun:
    """One run: where it sits in the spec order, its id, and everything it needs."""

    index: int
    run_id: str
    case: Case
    method: MethodEntry
    setting: tuple[tuple[str, Any], ...]  # (section.key, value) of the grid, applicable only
    config: dict  # method.config with the setting on top, as --config sections
    seed: int


@dataclass
class Plan:
    runs: list[PlannedRun]
    parameters: list[str]  # the grid keys, the table's parameter columns
    duplicates: int  # runs dropped because an earlier one had the same run id


def settings(spec: Spec) -> list[dict[str, Any]]:
    """Every setting of the grid, in order (before the per-method filtering)."""
    out: list[dict[str, Any]] = []
    if spec.grid.base:
        out.append({})
    if spec.grid.product:
        keys = [k for k, _ in spec.grid.product]
        for values in itertools.product(*(v for _, v in spec.grid.product)):
            out.append(dict(zip(keys, values)))
    for key, values in spec.grid.one_at_a_time:
        for v in values:
            out.append({key: v})
    return out


def method_settings(spec: Spec, method: MethodEntry) -> list[tuple[tuple[str, Any], ...]]:
    """The settings of one method: only the keys of sections it reads, duplicates once."""
    sections = METHOD_SECTIONS[method.method]
    seen: list[tuple[tuple[str, Any], ...]] = []
    for s in settings(spec):
        kept = tuple((k, v) for k, v in s.items() if k.split(".", 1)[0] in sections)
        # repr keeps 5 and 5.0 apart only if the user wrote them apart.
        if not any(repr(kept) == repr(other) for other in seen):
            seen.append(kept)
    return seen


def merged_config(method: MethodEntry, setting: tuple[tuple[str, Any], ...]) -> dict:
    """The method's config sections with the setting's values on top."""
    config = {section: dict(values) for section, values in method.config.items()}
    for key, value in setting:
        section, param = key.split(".", 1)
        config.setdefault(section, {})[param] = value
    return config


def make_plan(spec: Spec, cases: list[Case]) -> Plan:
    """Expand the spec over its prepared cases; no run starts."""
    import bioloc

    resolved: dict[tuple, str] = {}
    runs: list[PlannedRun] = []
    seen: set[str] = set()
    duplicates = 0
    for case in cases:
        for method in spec.methods:
            for setting in method_settings(spec, method):
                config = merged_config(method, setting)
                key = (method.name, repr(setting))
                if key not in resolved:
                    resolved[key] = effective_config(config, method.preset)
                for seed in spec.seeds:
                    rid = run_id(case_digest=case.digest, global_start=case.global_start,
                                 laser=case.laser, method=method.method,
                                 config_yaml=resolved[key], seed=seed,
                                 evaluation=spec.evaluation, version=bioloc.__version__)
                    if rid in seen:
                        duplicates += 1
                        continue
                    seen.add(rid)
                    runs.append(PlannedRun(index=len(runs), run_id=rid, case=case,
                                           method=method, setting=setting, config=config,
                                           seed=seed))
    return Plan(runs=runs, parameters=spec.grid.parameters(), duplicates=duplicates)
