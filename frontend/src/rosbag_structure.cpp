// The record structure of a ROS bag (format 2.0), checked before librosbag-storage reads
// it: rosbag trusts the lengths, offsets and sizes it finds (a corrupt length makes it
// allocate gigabytes or read past a buffer), so every one of them is checked against the
// file here first. http://wiki.ros.org/Bags/Format/2.0 describes the format.
#include "rosbag_structure.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <string>

#include "bioloc/core/error.hpp"

namespace bioloc::detail {
namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;
constexpr std::uint8_t kOpMessage = 0x02, kOpFileHeader = 0x03, kOpIndex = 0x04, kOpChunk = 0x05,
                       kOpChunkInfo = 0x06, kOpConnection = 0x07;
// A compressed chunk's declared size bounds the buffer rosbag allocates for it. Real chunks
// compress a few times at most (rosbag record writes 768 KiB chunks); these bounds refuse
// only sizes no recorder writes.
constexpr std::uint64_t kMaxChunkRatio = 4096;
constexpr std::uint64_t kMaxChunkSize = std::uint64_t{1} << 30;
// Record headers and connection headers are a few hundred bytes to a few kB; a larger one is
// a corrupt length, refused before it is read into memory.
constexpr std::uint64_t kMaxHeaderSize = std::uint64_t{1} << 24;

struct Record {
  std::uint64_t offset = 0;  // of its header length
  std::map<std::string, std::string> fields;
  std::uint64_t data_offset = 0, data_size = 0;
  [[nodiscard]] std::uint64_t end() const { return data_offset + data_size; }
};

// Random access to the file: only record headers and index data are read, never the
// messages (a bag may hold gigabytes).
class Checker {
 public:
  explicit Checker(const std::filesystem::path& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw InputError(path.string(), "cannot open");
    in_.seekg(0, std::ios::end);
    size_ = static_cast<std::uint64_t>(in_.tellg());
  }

  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const {
    char where[48];
    std::snprintf(where, sizeof where, " (at byte %llu)", static_cast<unsigned long long>(offset));
    throw InputError(path_.string(), what + where);
  }

  // Bytes [at, at + n), which the caller has checked lie inside the file.
  std::string read(std::uint64_t at, std::uint64_t n) {
    std::string out(n, '\0');
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(at));
    in_.read(out.data(), static_cast<std::streamsize>(n));
    if (static_cast<std::uint64_t>(in_.gcount()) != n) fail(at, "read error");
    return out;
  }

  std::uint32_t u32(std::uint64_t at) {
    const std::string b = read(at, 4);
    std::uint32_t v = 0;
    std::memcpy(&v, b.data(), 4);  // little-endian, as on every platform bioloc builds for
    return v;
  }

  // The `name=value` fields in [at, at + n), each a 4-byte length and its bytes.
  std::map<std::string, std::string> fields(std::uint64_t at, std::uint64_t n) {
    std::map<std::string, std::string> out;
    if (n > kMaxHeaderSize) fail(at, "corrupt record header (an implausible length)");
    const std::string bytes = read(at, n);
    for (std::uint64_t p = 0; p < n;) {
      if (n - p < 4) fail(at + p, "corrupt record header");
      std::uint32_t len = 0;
      std::memcpy(&len, bytes.data() + p, 4);
      if (len > n - p - 4) fail(at + p, "corrupt record header (a field runs past it)");
      const std::string field = bytes.substr(p + 4, len);
      const std::size_t eq = field.find('=');
      if (eq == std::string::npos) fail(at + p, "corrupt record header (a field without '=')");
      out[field.substr(0, eq)] = field.substr(eq + 1);
      p += 4 + len;
    }
    return out;
  }

  // A record at `at`: its header fields and where its data lies, all inside [at, limit).
  Record record(std::uint64_t at, std::uint64_t limit, const char* truncated_what) {
    Record r;
    r.offset = at;
    if (limit - at < 4) fail(at, std::string("truncated ") + truncated_what);
    const std::uint64_t header = u32(at);
    const std::uint64_t header_end = at + 4 + header;
    if (header_end + 4 > limit) fail(at, std::string("truncated ") + truncated_what);
    r.fields = fields(at + 4, header);
    r.data_size = u32(header_end);
    r.data_offset = header_end + 4;
    if (r.data_size > limit - r.data_offset) fail(at, std::string("truncated ") + truncated_what);
    return r;
  }

  template <class T>
  T field(const Record& r, const char* name) const {
    const auto it = r.fields.find(name);
    if (it == r.fields.end() || it->second.size() != sizeof(T)) {
      fail(r.offset, std::string("corrupt record: no field ") + name);
    }
    T v;
    std::memcpy(&v, it->second.data(), sizeof(T));
    return v;
  }

  std::uint8_t op(const Record& r) const { return field<std::uint8_t>(r, "op"); }

  // The records inside an uncompressed chunk's data: each one complete.
  void checkChunkContents(const Record& chunk) {
    for (std::uint64_t p = chunk.data_offset; p < chunk.end();) {
      const Record r = record(p, chunk.end(), "record inside a chunk");
      const std::uint8_t o = op(r);
      if (o != kOpMessage && o != kOpConnection)
        fail(p, "corrupt chunk (a record of another kind)");
      p = r.end();
    }
  }

  void checkChunk(const Record& r) {
    const auto c = r.fields.find("compression");
    const std::uint64_t size = field<std::uint32_t>(r, "size");
    if (c == r.fields.end()) fail(r.offset, "corrupt chunk: no compression field");
    if (c->second == "none") {
      if (size != r.data_size) fail(r.offset, "corrupt chunk: its size disagrees with its data");
      checkChunkContents(r);
    } else if (c->second == "bz2" || c->second == "lz4") {
      if (size > kMaxChunkSize || size > kMaxChunkRatio * (r.data_size + 1)) {
        fail(r.offset, "corrupt chunk: an implausible uncompressed size");
      }
    } else {
      fail(r.offset, "unknown chunk compression '" + c->second + "'");
    }
  }

  void check() {
    const std::string magic = size_ >= kMagicSize ? read(0, kMagicSize) : std::string();
    if (magic != kMagic) {
      if (magic.compare(0, 9, "#ROSBAG V") == 0) {
        throw InputError(path_.string(), "bag format " + magic.substr(9, 3) +
                                             " (bioloc reads format 2.0, ROS 1's since 2010)");
      }
      throw InputError(path_.string(), "not a ROS bag (no '#ROSBAG V2.0' line)");
    }
    const std::uint64_t end = size_;
    const Record header = record(kMagicSize, end, "bag header");
    if (op(header) != kOpFileHeader) fail(kMagicSize, "corrupt bag header");
    const std::uint64_t index_pos = field<std::uint64_t>(header, "index_pos");
    const std::uint32_t connections = field<std::uint32_t>(header, "conn_count");
    const std::uint32_t chunks = field<std::uint32_t>(header, "chunk_count");
    if (index_pos == 0) {
      throw InputError(path_.string(),
                       "unindexed bag (its recording was cut off); `rosbag reindex` repairs it");
    }
    // The top-level records, to the end of the file: chunks and their index records, then
    // from index_pos the connection and chunk info records.
    std::map<std::uint64_t, std::uint64_t> chunk_sizes;  // chunk offset -> uncompressed size
    std::optional<std::uint64_t> chunk_size;             // of the chunk the index follows
    std::uint32_t seen_connections = 0, seen_chunk_infos = 0;
    bool index_found = false;
    for (std::uint64_t p = header.end(); p < end;) {
      if (p == index_pos) index_found = true;
      const Record r = record(p, end, "bag (a record runs past the end of the file)");
      const std::uint8_t o = op(r);
      if (!index_found) {
        if (o == kOpChunk) {
          checkChunk(r);
          chunk_size = field<std::uint32_t>(r, "size");
          chunk_sizes[p] = *chunk_size;
        } else if (o == kOpIndex) {
          const std::uint32_t count = field<std::uint32_t>(r, "count");
          if (!chunk_size || r.data_size != std::uint64_t{count} * 12) {
            fail(p, "corrupt index record");
          }
          const std::string entries = read(r.data_offset, r.data_size);
          for (std::uint32_t k = 0; k < count; ++k) {
            std::uint32_t offset = 0;
            std::memcpy(&offset, entries.data() + 12 * std::size_t{k} + 8, 4);
            if (offset >= *chunk_size) fail(p, "corrupt index record (an offset beyond its chunk)");
          }
        } else {
          fail(p, "corrupt bag (an unexpected record before the index)");
        }
      } else if (o == kOpConnection) {
        ++seen_connections;
        (void)fields(r.data_offset, r.data_size);  // its connection header
      } else if (o == kOpChunkInfo) {
        ++seen_chunk_infos;
        const std::uint64_t at = field<std::uint64_t>(r, "chunk_pos");
        const std::uint32_t count = field<std::uint32_t>(r, "count");
        if (chunk_sizes.count(at) == 0 || r.data_size != std::uint64_t{count} * 8) {
          fail(p, "corrupt chunk info record");
        }
      } else {
        fail(p, "corrupt bag index (an unexpected record)");
      }
      p = r.end();
    }
    if (!index_found || seen_connections != connections || seen_chunk_infos != chunks) {
      throw InputError(path_.string(),
                       "truncated or corrupt bag: its index is missing or incomplete (a "
                       "recording cut off? `rosbag reindex` repairs it)");
    }
  }

 private:
  std::filesystem::path path_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
};

}  // namespace

void checkBagStructure(const std::filesystem::path& path) { Checker(path).check(); }

}  // namespace bioloc::detail
