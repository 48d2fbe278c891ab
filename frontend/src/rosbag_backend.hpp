#pragma once

// The bag backend: the code that links librosbag-storage (14 shared libraries, libpython
// among them), behind an interface of plain structs. In a shared build it is the module
// libbioloc_rosbag.so, which bioloc::frontend opens with dlopen() the first time a bag is
// read (rosbag_backend_loader.cpp), so that a process that reads no bag never maps those
// libraries; in a static build it is linked in. Its sources are frontend/rosbag_backend/.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "bioloc/frontend/rosbag_reader.hpp"
#include "rosbag_messages.hpp"

namespace bioloc::detail {

/// The messages of one topic of an open bag, in bag (record time) order.
class BagMessageStream {
 public:
  virtual ~BagMessageStream() = default;
  /// The next message decoded, or nullopt at the end.
  /// @throws std::exception with a short reason when it does not decode.
  virtual std::optional<BagMessage> next() = 0;
};

/// A bag opened by librosbag-storage, its index read.
class BagStorage {
 public:
  virtual ~BagStorage() = default;
  /// Topics, types, counts and stamps from the index.
  [[nodiscard]] virtual const BagSummary& summary() const = 0;
  /// A stream over `topic` (which is in summary()), decoded as `kind`.
  /// @throws std::exception with a short reason when the topic cannot be read.
  [[nodiscard]] virtual std::unique_ptr<BagMessageStream> messages(const std::string& topic,
                                                                   BagMessageKind kind) const = 0;
};

/// Bumped whenever this header or the structs it uses change: a module of another version
/// is refused instead of being called with another layout.
inline constexpr int kBagBackendInterface = 1;

/// What the backend exports (bioloc_rosbag_backend()).
struct BagBackend {
  int interface_version;       ///< kBagBackendInterface of the backend's build
  const char* bioloc_version;  ///< PROJECT_VERSION of the backend's build
  /// Checks the bag's record structure, then opens it and reads its index.
  /// @throws InputError naming the file (not a bag, truncated, unindexed, corrupt index).
  std::unique_ptr<BagStorage> (*open)(const std::filesystem::path& path);
};

/// The backend, loaded on first use. A shared build looks for the module in the directory
/// `bioloc` beside the libbioloc_frontend it is part of (build tree and install prefix
/// alike), or at $BIOLOC_ROSBAG_BACKEND when that is set.
/// @throws InputError naming `bag` when the module is missing or does not load.
const BagBackend& bagBackend(const std::filesystem::path& bag);

}  // namespace bioloc::detail

/// The backend's one exported symbol (C linkage: looked up by name with dlsym).
extern "C" const bioloc::detail::BagBackend* bioloc_rosbag_backend();
