#include "bioloc/maps/ros_map_io.hpp"

#include <charconv>
#include <fstream>
#include <string>
#include <system_error>

#include "bioloc/core/error.hpp"
#include "bioloc/io/output_file.hpp"
#include "bioloc/io/output_path.hpp"

namespace bioloc {
namespace {

constexpr std::uint16_t kFreePixel = 254;
constexpr std::uint16_t kOccupiedPixel = 0;
constexpr std::uint16_t kUnknownPixel = 205;

Occupancy classify(double p, const RosMapMetadata& meta) {
  // Occupied is tested first, as map_server does.
  if (p > meta.occupied_thresh) {
    return Occupancy::Occupied;
  }
  if (p < meta.free_thresh) {
    return Occupancy::Free;
  }
  return Occupancy::Unknown;
}

/// Shortest text that parses back to exactly the same double.
std::string roundTripText(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return {buffer, result.ptr};
}

/// A YAML double-quoted scalar, so that any file name survives.
std::string quotedYaml(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out.push_back('\\');
    }
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

std::uint16_t pixelOf(Occupancy o) {
  switch (o) {
    case Occupancy::Free:
      return kFreePixel;
    case Occupancy::Occupied:
      return kOccupiedPixel;
    case Occupancy::Unknown:
      break;
  }
  return kUnknownPixel;
}

}  // namespace

std::array<Occupancy, 256> pixelClassification(const RosMapMetadata& meta) {
  std::array<Occupancy, 256> table{};
  for (int value = 0; value < 256; ++value) {
    const int v = meta.negate ? 255 - value : value;
    Occupancy o = Occupancy::Unknown;
    if (meta.mode == RosMapMode::Raw) {
      if (v <= 100) {
        o = classify(v / 100.0, meta);
      }
    } else {
      o = classify((255 - v) / 255.0, meta);
    }
    table[static_cast<std::size_t>(value)] = o;
  }
  return table;
}

OccupancyGrid occupancyFromImage(const PgmImage& image, const RosMapMetadata& meta) {
  const GridGeometry geometry{meta.origin_x, meta.origin_y, meta.resolution, image.width,
                              image.height};
  OccupancyGrid grid(geometry);
  const std::array<Occupancy, 256> table = pixelClassification(meta);
  for (int row = 0; row < image.height; ++row) {
    const int iy = image.height - 1 - row;  // image rows run top-down, grid rows bottom-up
    for (int ix = 0; ix < image.width; ++ix) {
      grid.set(ix, iy, table[image.at8(ix, row)]);
    }
  }
  return grid;
}

OccupancyGrid loadRosMap(const std::filesystem::path& yaml_path) {
  const RosMapMetadata meta = readRosMapMetadata(yaml_path);
  std::error_code error;
  if (!std::filesystem::is_regular_file(meta.image, error)) {
    throw InputError(yaml_path.string(), meta.image_line,
                     "image file '" + meta.image.string() + "' not found");
  }
  return occupancyFromImage(readPgm(meta.image), meta);
}

void saveRosMap(const OccupancyGrid& map, const std::filesystem::path& yaml_path) {
  const GridGeometry& g = map.geometry();
  if (g.width <= 0 || g.height <= 0) {
    throw InputError(yaml_path.string(), "cannot save an empty map");
  }
  io::checkOutputFile(yaml_path);  // before the PGM, so a refused YAML leaves no new image
  const std::filesystem::path image_name = yaml_path.stem().string() + ".pgm";
  PgmImage image;
  image.width = g.width;
  image.height = g.height;
  image.maxval = 255;
  image.samples.resize(g.size());
  for (int iy = 0; iy < g.height; ++iy) {
    const auto row = static_cast<std::size_t>(g.height - 1 - iy);
    for (int ix = 0; ix < g.width; ++ix) {
      image.samples[row * static_cast<std::size_t>(g.width) + static_cast<std::size_t>(ix)] =
          pixelOf(map.at(ix, iy));
    }
  }
  writePgm(image, yaml_path.parent_path() / image_name);

  const std::string yaml = "image: " + quotedYaml(image_name.string()) + '\n' +
                           "resolution: " + roundTripText(g.resolution) + '\n' + "origin: [" +
                           roundTripText(g.origin_x) + ", " + roundTripText(g.origin_y) +
                           ", 0.0]\n" +
                           "negate: 0\n"
                           "occupied_thresh: 0.65\n"
                           "free_thresh: 0.196\n"
                           "mode: trinary\n";
  io::writeFileAtomically(yaml_path, yaml);
}

}  // namespace bioloc
