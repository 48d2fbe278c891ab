#include "bioloc/frontend/cloud_io.hpp"

#include <bit>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <system_error>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/cloud_scan_log.hpp"
#include "bioloc/io/output_file.hpp"

namespace bioloc {
namespace {

constexpr std::size_t kKittiRecordBytes = 16;  // x, y, z, intensity as float32

float littleEndianFloat(const unsigned char* bytes) {
  const std::uint32_t bits =
      static_cast<std::uint32_t>(bytes[0]) | (static_cast<std::uint32_t>(bytes[1]) << 8) |
      (static_cast<std::uint32_t>(bytes[2]) << 16) | (static_cast<std::uint32_t>(bytes[3]) << 24);
  return std::bit_cast<float>(bits);
}

void appendLittleEndian(std::string& out, float value) {
  const auto bits = std::bit_cast<std::uint32_t>(value);
  for (int shift = 0; shift < 32; shift += 8) {
    out.push_back(static_cast<char>((bits >> shift) & 0xffu));
  }
}

std::string lowerCase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

Cloud3D readKittiBin(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path.string(), "is a directory, not a KITTI .bin file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path.string(), "read error");
  if (bytes.size() % kKittiRecordBytes != 0) {
    throw InputError(path.string(), "size " + std::to_string(bytes.size()) +
                                        " bytes is not a multiple of 16 (a KITTI .bin holds "
                                        "x, y, z, intensity as float32 per point)");
  }
  Cloud3D cloud(bytes.size() / kKittiRecordBytes);
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const unsigned char* record = data + i * kKittiRecordBytes;
    cloud[i] = {littleEndianFloat(record), littleEndianFloat(record + 4),
                littleEndianFloat(record + 8)};
  }
  return cloud;
}

void writeKittiBin(const std::filesystem::path& path, const Cloud3D& cloud) {
  std::string bytes;
  bytes.reserve(cloud.size() * kKittiRecordBytes);
  for (const Eigen::Vector3f& p : cloud) {
    appendLittleEndian(bytes, p.x());
    appendLittleEndian(bytes, p.y());
    appendLittleEndian(bytes, p.z());
    appendLittleEndian(bytes, 0.0f);
  }
  io::writeFileAtomically(path, bytes);
}

void writePcd(const std::filesystem::path& path, const Cloud3D& cloud) {
  if (cloud.empty()) {
    // Kept from the PCL writer, which refuses a cloud without points: callers rely on it.
    throw std::invalid_argument(path.string() + ": cannot write an empty cloud");
  }
  // Binary PCD v0.7, as PCL's savePCDFileBinary writes an XYZ cloud.
  const std::string n = std::to_string(cloud.size());
  std::string bytes =
      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
      "TYPE F F F\nCOUNT 1 1 1\nWIDTH " +
      n + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA binary\n";
  bytes.reserve(bytes.size() + cloud.size() * 12);
  for (const Eigen::Vector3f& p : cloud) {
    appendLittleEndian(bytes, p.x());
    appendLittleEndian(bytes, p.y());
    appendLittleEndian(bytes, p.z());
  }
  io::writeFileAtomically(path, bytes);
}

Cloud3D readCloud(const std::filesystem::path& path) {
  const std::string ext = lowerCase(path.extension().string());
  if (ext == ".pcd") return readPcd(path);
  if (ext == ".bin") return readKittiBin(path);
  const std::string inner = ext == ".gz" ? lowerCase(path.stem().extension().string()) : ext;
  if (inner == ".dat" || inner == ".txt") {
    std::vector<ScanLogEntry> scans = readScanLog(path);
    if (scans.size() != 1) {
      throw InputError(path.string(), "holds " + std::to_string(scans.size()) +
                                          " scans (NODE lines); expected one");
    }
    return std::move(scans.front().points);
  }
  throw InputError(path.string(),
                   "unknown point cloud format: expected .pcd, a KITTI .bin or an OctoMap "
                   "scan log (.dat or .txt, optionally .gz)");
}

}  // namespace bioloc
