// The extension module bioloc._core; the package bioloc re-exports its names.
#include "common.hpp"

PYBIND11_MODULE(_core, m) {
  namespace bp = bioloc::python;
  m.doc() =
      "bioloc._core: global localization of a robot on 2D maps from LiDAR (the C++ library "
      "bioloc). Import the package bioloc instead.";
  PYBIND11_NUMPY_DTYPE(bp::TrajectoryRow, stamp, x, y, yaw);
  bp::registerErrors(m);
  bp::registerMap(m);
  bp::registerLocalizer(m);
  bp::registerLogs(m);
  bp::registerRun(m);
  bp::registerEvaluate(m);
  bp::registerStudyRun(m);
  bp::registerCloud(m);
  bp::registerTum(m);
  bp::registerOutput(m);
}
