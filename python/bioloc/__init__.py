"""bioloc: global localization of a mobile robot on a 2D map from LiDAR.

Python bindings of the C++ library bioloc (pose-cell network and MCL localizers, CARMEN
logs, ROS/OctoMap maps, the evaluator). Arrays go in and out as numpy arrays; the runs and
updates release the GIL.

- Map.load(path, z_min=None, z_max=None): a ROS map YAML or an OctoMap height band.
- Localizer(map, method="posecell", ...): a localizer fed one scan at a time.
- localize_log(map, log_path, ...): a whole run over a CARMEN log, like `bioloc localize`.
- read_log(path): the laser messages of a CARMEN log.
- read_tum(path): a TUM trajectory as a structured array (stamp, x, y, yaw).
- project_cloud(points, z_min, z_max, ...): a 3D LiDAR cloud to the ranges of a planar scan.
- evaluate(estimate, groundtruth, meta=None): the report of `bioloc evaluate --json`.
- InputError, ConfigError: the library's errors (both ValueErrors), with the CLI's messages.
"""

from ._core import (
    ConfigError,
    Estimate,
    InputError,
    Localizer,
    Map,
    evaluate,
    localize_log,
    project_cloud,
    read_log,
    read_tum,
    relative_motion,
    write_file,
)
from ._core import config_yaml, run_localization, version as __version__  # bioloc.study

#: The numpy dtype of the trajectories localize_log returns and evaluate accepts.
import numpy as _np

TRAJECTORY_DTYPE = _np.dtype([("stamp", "<f8"), ("x", "<f8"), ("y", "<f8"), ("yaw", "<f8")])

__all__ = [
    "ConfigError",
    "Estimate",
    "InputError",
    "Localizer",
    "Map",
    "TRAJECTORY_DTYPE",
    "evaluate",
    "localize_log",
    "project_cloud",
    "read_log",
    "read_tum",
    "relative_motion",
    "write_file",
]
