#pragma once

// The one door to a bag for the bag reader: its index and its messages, decoded into plain
// structs by the bag backend (rosbag_backend.hpp, the only code that links librosbag-storage),
// with errors that name the file, the topic and the message.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "bioloc/frontend/cloud_types.hpp"
#include "bioloc/frontend/rosbag_reader.hpp"
#include "rosbag_messages.hpp"

namespace bioloc::detail {

/// Points of a PointCloud2 (x, y, z as float32 or float64, any endianness), in the
/// cloud's frame; NaN points are kept (consumers skip them).
/// @throws std::invalid_argument with a short reason for an inconsistent layout.
Cloud3D decodePointCloud2(const BagPointCloud& cloud);

class BagStorage;
class BagMessageStream;

/// An opened bag.
class BagFile {
 public:
  /// Opens the bag (through the bag backend, loaded on first use) and reads its index.
  /// @throws InputError naming the file (not a bag, truncated, unindexed, ...; no backend).
  explicit BagFile(const std::filesystem::path& path);
  ~BagFile();
  BagFile(const BagFile&) = delete;
  BagFile& operator=(const BagFile&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] const BagSummary& summary() const;
  /// The topic of that name, or null.
  [[nodiscard]] const BagTopic* topic(const std::string& name) const;

  /// The messages of one topic in bag (record time) order, decoded by the topic's type
  /// (one of ros_types).
  class Cursor {
   public:
    ~Cursor();
    Cursor(Cursor&&) noexcept;
    Cursor& operator=(Cursor&&) noexcept;
    /// The next message, or nullopt at the end.
    /// @throws InputError "FILE: topic T, message N: ..." when it does not decode.
    std::optional<BagMessage> next();
    /// Messages returned so far (the 1-based index of the last one).
    [[nodiscard]] std::size_t count() const;

   private:
    friend class BagFile;
    Cursor(std::filesystem::path path, std::string topic);
    [[noreturn]] void fail(const std::string& what) const;

    std::filesystem::path path_;
    std::string topic_;
    std::unique_ptr<BagMessageStream> stream_;
    std::size_t count_ = 0;
  };

  /// A cursor over `topic`, which must exist and be of a type in ros_types.
  [[nodiscard]] Cursor messages(const std::string& topic) const;

 private:
  std::filesystem::path path_;
  std::unique_ptr<BagStorage> storage_;
};

}  // namespace bioloc::detail
