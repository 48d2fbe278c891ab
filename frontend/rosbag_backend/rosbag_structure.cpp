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
#include <set>
#include <string>

#include <bzlib.h>
#include <roslz4/lz4s.h>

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

  // The records of a chunk's uncompressed data, each complete: the offsets of its message
  // records (where the index may point).
  std::set<std::uint64_t> chunkRecords(const Record& chunk, const std::string& data) const {
    std::set<std::uint64_t> messages;
    const std::uint64_t n = data.size();
    for (std::uint64_t p = 0; p < n;) {
      std::uint32_t header = 0, size = 0;
      if (n - p < 8) fail(chunk.offset, "corrupt chunk (a truncated record inside it)");
      std::memcpy(&header, data.data() + p, 4);
      if (header > n - p - 8) fail(chunk.offset, "corrupt chunk (a truncated record inside it)");
      std::map<std::string, std::string> f;
      for (std::uint64_t q = p + 4; q < p + 4 + header;) {
        std::uint32_t len = 0;
        if (p + 4 + header - q < 4) fail(chunk.offset, "corrupt chunk (a bad record header)");
        std::memcpy(&len, data.data() + q, 4);
        if (len > p + 4 + header - q - 4) fail(chunk.offset, "corrupt chunk (a bad record header)");
        const std::string field = data.substr(q + 4, len);
        const std::size_t eq = field.find('=');
        if (eq == std::string::npos) fail(chunk.offset, "corrupt chunk (a bad record header)");
        f[field.substr(0, eq)] = field.substr(eq + 1);
        q += 4 + len;
      }
      std::memcpy(&size, data.data() + p + 4 + header, 4);
      if (size > n - p - 8 - header)
        fail(chunk.offset, "corrupt chunk (a truncated record inside it)");
      const auto o = f.find("op");
      if (o == f.end() || o->second.size() != 1)
        fail(chunk.offset, "corrupt chunk (a record without op)");
      if (o->second[0] == static_cast<char>(kOpMessage)) {
        messages.insert(p);
      } else if (o->second[0] != static_cast<char>(kOpConnection)) {
        fail(chunk.offset, "corrupt chunk (a record of another kind)");
      }
      p += 8 + header + size;
    }
    return messages;
  }

  // A chunk's data, decompressed as rosbag would, into the size the chunk declares.
  std::string chunkData(const Record& r) {
    const auto c = r.fields.find("compression");
    const std::uint64_t size = field<std::uint32_t>(r, "size");
    if (c == r.fields.end()) fail(r.offset, "corrupt chunk: no compression field");
    if (c->second == "none") {
      if (size != r.data_size) fail(r.offset, "corrupt chunk: its size disagrees with its data");
      return read(r.data_offset, r.data_size);
    }
    if (c->second != "bz2" && c->second != "lz4") {
      fail(r.offset, "unknown chunk compression '" + c->second + "'");
    }
    if (size > kMaxChunkSize || size > kMaxChunkRatio * (r.data_size + 1)) {
      fail(r.offset, "corrupt chunk: an implausible uncompressed size");
    }
    std::string in = read(r.data_offset, r.data_size);
    std::string out(size, '\0');
    unsigned int produced = static_cast<unsigned int>(size);
    const bool ok =
        c->second == "bz2"
            ? BZ2_bzBuffToBuffDecompress(out.data(), &produced, in.data(),
                                         static_cast<unsigned int>(in.size()), 0, 0) == BZ_OK
            : roslz4_buffToBuffDecompress(in.data(), static_cast<unsigned int>(in.size()),
                                          out.data(), &produced) == ROSLZ4_OK;
    if (!ok || produced != size)
      fail(r.offset, "corrupt chunk: its " + c->second + " data does not decompress");
    return out;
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
    std::set<std::uint64_t> chunk_offsets;
    std::set<std::uint64_t> chunk_messages;  // message offsets in the chunk the index follows
    bool in_chunk = false;
    std::uint32_t seen_connections = 0, seen_chunk_infos = 0;
    bool index_found = false;
    for (std::uint64_t p = header.end(); p < end;) {
      if (p == index_pos) index_found = true;
      const Record r = record(p, end, "bag (a record runs past the end of the file)");
      const std::uint8_t o = op(r);
      if (!index_found) {
        if (o == kOpChunk) {
          chunk_messages = chunkRecords(r, chunkData(r));
          chunk_offsets.insert(p);
          in_chunk = true;
        } else if (o == kOpIndex) {
          const std::uint32_t count = field<std::uint32_t>(r, "count");
          if (!in_chunk || r.data_size != std::uint64_t{count} * 12) {
            fail(p, "corrupt index record");
          }
          const std::string entries = read(r.data_offset, r.data_size);
          for (std::uint32_t k = 0; k < count; ++k) {
            std::uint32_t offset = 0;
            std::memcpy(&offset, entries.data() + 12 * std::size_t{k} + 8, 4);
            if (chunk_messages.count(offset) == 0) {
              fail(p, "corrupt index record (an offset that is not a message in its chunk)");
            }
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
        if (chunk_offsets.count(at) == 0 || r.data_size != std::uint64_t{count} * 8) {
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
