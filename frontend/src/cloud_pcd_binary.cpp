// DATA binary and DATA binary_compressed bodies of PCD files. Values are in this machine's
// byte order, as PCL writes them.

#include <cstdint>
#include <cstring>

#include "bioloc/core/error.hpp"
#include "cloud_pcd_header.hpp"

namespace bioloc::detail {
namespace {

// Where one coordinate sits: bytes before it in a packed point record, and its size.
struct AxisSlot {
  std::size_t offset = 0;
  int size = 4;  // float or double
};

// The slots of x, y and z. Integer coordinates are refused rather than guessed at (their unit
// is not stated anywhere in the file).
std::array<AxisSlot, 3> floatAxisSlots(const PcdLayout& layout, const std::string& source) {
  std::array<AxisSlot, 3> slots{};
  for (std::size_t a = 0; a < 3; ++a) {
    const std::size_t field = layout.axes[a];
    if (layout.types[field] != 'F') {
      throw InputError(source, "field '" + layout.fields[field] + "' is not a float");
    }
    for (std::size_t i = 0; i < field; ++i) {
      slots[a].offset +=
          static_cast<std::size_t>(layout.sizes[i]) * static_cast<std::size_t>(layout.counts[i]);
    }
    slots[a].size = layout.sizes[field];
  }
  return slots;
}

float readCoordinate(const char* at, int size) {
  if (size == 4) {
    float value = 0.0F;
    std::memcpy(&value, at, sizeof value);
    return value;
  }
  double wide = 0.0;
  std::memcpy(&wide, at, sizeof wide);
  return narrowToFloat(wide);
}

std::uint32_t readUint32(std::string_view bytes, std::size_t offset) {
  std::uint32_t value = 0;
  std::memcpy(&value, bytes.data() + offset, sizeof value);
  return value;
}

}  // namespace

Cloud3D decodePcdBinary(const PcdLayout& layout, std::string_view body, const std::string& source) {
  const std::size_t bytes = layout.points * layout.point_bytes;
  if (body.size() < bytes) {
    throw InputError(source, "binary data holds " + std::to_string(body.size()) +
                                 " bytes, the header promises " + std::to_string(bytes) +
                                 " (truncated file?)");
  }
  const std::array<AxisSlot, 3> slots = floatAxisSlots(layout, source);
  Cloud3D cloud(layout.points);
  for (std::size_t p = 0; p < layout.points; ++p) {
    const char* record = body.data() + p * layout.point_bytes;
    for (std::size_t a = 0; a < 3; ++a) {
      cloud[p][static_cast<Eigen::Index>(a)] =
          readCoordinate(record + slots[a].offset, slots[a].size);
    }
  }
  return cloud;
}

Cloud3D decodePcdCompressed(const PcdLayout& layout, std::string_view body,
                            const std::string& source) {
  if (layout.points == 0) return {};
  const std::size_t unpacked_bytes = layout.points * layout.point_bytes;
  constexpr std::size_t kSizesBytes = 2 * sizeof(std::uint32_t);
  if (body.size() < kSizesBytes) throw InputError(source, "binary_compressed data is truncated");
  const std::uint32_t compressed_size = readUint32(body, 0);
  const std::uint32_t uncompressed_size = readUint32(body, sizeof(std::uint32_t));
  if (uncompressed_size != unpacked_bytes) {
    throw InputError(source, "binary_compressed data unpacks to " +
                                 std::to_string(uncompressed_size) +
                                 " bytes, the header promises " + std::to_string(unpacked_bytes));
  }
  if (compressed_size == 0 || body.size() - kSizesBytes < compressed_size) {
    throw InputError(source, "binary_compressed data is truncated");
  }
  const std::array<AxisSlot, 3> slots = floatAxisSlots(layout, source);
  const std::string data =
      decompressLzf(body.substr(kSizesBytes, compressed_size), unpacked_bytes, source);
  // Struct-of-arrays: each field's values of all points lie together, in FIELDS order, so a
  // field's block starts at points times its offset in a packed record.
  Cloud3D cloud(layout.points);
  for (std::size_t a = 0; a < 3; ++a) {
    const char* block = data.data() + layout.points * slots[a].offset;
    const auto size = static_cast<std::size_t>(slots[a].size);
    for (std::size_t p = 0; p < layout.points; ++p) {
      cloud[p][static_cast<Eigen::Index>(a)] = readCoordinate(block + p * size, slots[a].size);
    }
  }
  return cloud;
}

}  // namespace bioloc::detail
