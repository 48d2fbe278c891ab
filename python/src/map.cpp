// bioloc.Map: a 2D occupancy map loaded from a ROS map YAML or an OctoMap height band.
#include <cstdint>
#include <memory>

#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/maps/map_loader.hpp"
#include "common.hpp"

namespace bioloc::python {
namespace {

// The PGM values saveRosMap writes (maps/src/ros_map_io.cpp).
std::uint8_t pixelOf(Occupancy o) {
  switch (o) {
    case Occupancy::Free:
      return 254;
    case Occupancy::Occupied:
      return 0;
    case Occupancy::Unknown:
      break;
  }
  return 205;
}

}  // namespace

void registerMap(py::module_& m) {
  py::class_<OccupancyGrid, std::shared_ptr<OccupancyGrid>>(
      m, "Map", "A 2D occupancy map (free, occupied, unknown cells) to localize on.")
      .def_static(
          "load",
          [](const py::object& path, std::optional<double> z_min, std::optional<double> z_max) {
            MapLoadOptions options;
            options.z_min = z_min;
            options.z_max = z_max;
            const std::string p = pathOf(path);
            py::gil_scoped_release release;
            return std::make_shared<OccupancyGrid>(loadMap(p, options));
          },
          py::arg("path"), py::arg("z_min") = py::none(), py::arg("z_max") = py::none(),
          "Load a ROS map (.yaml/.yml) or the height band z_min..z_max (m) of an OctoMap "
          "(.bt/.ot). Raises InputError naming the file for a bad file, ConfigError for a bad "
          "band.")
      .def_property_readonly(
          "resolution", [](const OccupancyGrid& g) { return g.geometry().resolution; },
          "Metres per cell.")
      .def_property_readonly(
          "origin",
          [](const OccupancyGrid& g) {
            return py::make_tuple(g.geometry().origin_x, g.geometry().origin_y);
          },
          "(x, y) in metres of the lower-left corner of the map (the ROS YAML's origin).")
      .def_property_readonly(
          "shape",
          [](const OccupancyGrid& g) {
            return py::make_tuple(g.geometry().height, g.geometry().width);
          },
          "(height, width) in cells, the shape of occupancy.")
      .def_property_readonly(
          "occupancy",
          [](const OccupancyGrid& g) {
            const GridGeometry& geo = g.geometry();
            py::array_t<std::uint8_t> out({geo.height, geo.width});
            auto a = out.mutable_unchecked<2>();
            for (int iy = 0; iy < geo.height; ++iy) {
              const py::ssize_t row = geo.height - 1 - iy;
              for (int ix = 0; ix < geo.width; ++ix) a(row, ix) = pixelOf(g.at(ix, iy));
            }
            return out;
          },
          "The cells as a numpy uint8 array of shape (height, width) in the PGM's values and "
          "orientation (row 0 at the top, the largest y): 254 free, 0 occupied, 205 unknown.")
      .def("__repr__", [](const OccupancyGrid& g) {
        const GridGeometry& geo = g.geometry();
        return "<bioloc.Map " + std::to_string(geo.width) + "x" + std::to_string(geo.height) +
               " cells, " + std::to_string(geo.resolution) + " m>";
      });
}

}  // namespace bioloc::python
