"""Run ids: what makes two runs the same run, hashed.

A run id is a hash of the case's content (not its path), the localizer, the effective
parameters (the preset and every override resolved by the library, so an override equal
to the default changes nothing), the seed, the evaluation settings and the bioloc
version. A table keyed by run id can therefore be resumed, moved, or merged safely.
"""

from __future__ import annotations

import hashlib
import json


def run_id(*, case_digest: str, global_start: bool, laser: str, method: str,
           config_yaml: str, seed: int, evaluation: dict, version: str) -> str:
    """The 16-hex-digit id of one run."""
    identity = {
        "case": case_digest,
        "global": global_start,
        "laser": laser,
        "method": method,
        "config": config_yaml,
        "seed": seed,
        "evaluation": {k: evaluation[k] for k in sorted(evaluation)},
        "bioloc": version,
    }
    text = json.dumps(identity, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:16]
