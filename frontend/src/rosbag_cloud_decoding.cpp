// sensor_msgs/PointCloud2 to bioloc's Cloud3D: the x, y, z fields, checked against the
// buffer before any read (a bag is untrusted input).
#include <bit>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "rosbag_file.hpp"

namespace bioloc::detail {
namespace {

constexpr std::uint8_t kFloat32 = 7;  // sensor_msgs/PointField datatypes
constexpr std::uint8_t kFloat64 = 8;

struct Coordinate {
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
};

Coordinate findField(const BagPointCloud& cloud, const char* name) {
  for (const BagPointField& f : cloud.fields) {
    if (f.name != name) continue;
    if (f.datatype != kFloat32 && f.datatype != kFloat64) {
      throw std::invalid_argument(std::string("field ") + name +
                                  " is not FLOAT32 or FLOAT64 (datatype " +
                                  std::to_string(f.datatype) + ")");
    }
    const std::uint64_t size = f.datatype == kFloat32 ? 4 : 8;
    if (static_cast<std::uint64_t>(f.offset) + size > cloud.point_step) {
      throw std::invalid_argument(std::string("field ") + name + " lies beyond point_step");
    }
    return {f.offset, f.datatype};
  }
  throw std::invalid_argument(std::string("no field ") + name);
}

template <class T>
T load(const std::uint8_t* p, bool swap) {
  using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  U bits;
  std::memcpy(&bits, p, sizeof bits);
  if (swap) {
    if constexpr (sizeof(T) == 4) {
      bits = __builtin_bswap32(bits);  // std::byteswap is C++23
    } else {
      bits = __builtin_bswap64(bits);
    }
  }
  return std::bit_cast<T>(bits);
}

float read(const std::uint8_t* point, const Coordinate& c, bool swap) {
  if (c.datatype == kFloat32) return load<float>(point + c.offset, swap);
  return static_cast<float>(load<double>(point + c.offset, swap));
}

}  // namespace

Cloud3D decodePointCloud2(const BagPointCloud& cloud) {
  const Coordinate x = findField(cloud, "x");
  const Coordinate y = findField(cloud, "y");
  const Coordinate z = findField(cloud, "z");
  const std::uint64_t width = cloud.width, height = cloud.height;
  const std::uint64_t point_step = cloud.point_step, row_step = cloud.row_step;
  if (width * point_step > row_step) {
    throw std::invalid_argument("row_step " + std::to_string(row_step) +
                                " is shorter than width * point_step");
  }
  if (height * row_step > cloud.data.size()) {
    throw std::invalid_argument(
        "data holds " + std::to_string(cloud.data.size()) +
        " bytes, fewer than height * row_step = " + std::to_string(height * row_step));
  }
  // An empty cloud ends here: with width 0, a height of 2^32 rows would loop for nothing.
  if (width == 0 || height == 0) return {};
  const bool swap = cloud.big_endian != (std::endian::native == std::endian::big);
  Cloud3D points;
  points.reserve(width * height);
  for (std::uint64_t r = 0; r < height; ++r) {
    const std::uint8_t* row = cloud.data.data() + r * row_step;
    for (std::uint64_t i = 0; i < width; ++i) {
      const std::uint8_t* p = row + i * point_step;
      points.emplace_back(read(p, x, swap), read(p, y, swap), read(p, z, swap));
    }
  }
  return points;
}

}  // namespace bioloc::detail
