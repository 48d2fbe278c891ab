// The bag backend (rosbag_backend.hpp), found and opened the first time a bag is read.
#include <stdexcept>
#include <string>

#include "bioloc/core/error.hpp"
#include "rosbag_backend.hpp"

#if BIOLOC_ROSBAG_MODULE
#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#endif

namespace bioloc::detail {
namespace {

namespace fs = std::filesystem;

#if BIOLOC_ROSBAG_MODULE

// The module's file name, as frontend/CMakeLists.txt builds and installs it.
constexpr const char* kModuleName = "libbioloc_rosbag.so";

// $BIOLOC_ROSBAG_BACKEND, or bioloc/libbioloc_rosbag.so beside this library: the same
// layout in the build tree (frontend/) and in an install (lib/), found from where the
// dynamic loader mapped libbioloc_frontend rather than from the program's own location.
fs::path modulePath() {
  if (const char* env = std::getenv("BIOLOC_ROSBAG_BACKEND"); env != nullptr && *env != '\0') {
    return env;
  }
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&modulePath), &info) == 0 || info.dli_fname == nullptr) {
    return kModuleName;  // not expected; a bare name leaves it to the dynamic loader's search
  }
  return fs::path(info.dli_fname).parent_path() / "bioloc" / kModuleName;
}

// The backend of the module at `path`, checked to be of this build's interface.
// @throws std::runtime_error with dlerror()'s reason or the mismatch.
const BagBackend& loadModule(const fs::path& path) {
  // RTLD_LOCAL: the ROS libraries' symbols stay out of the process's global scope.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw std::runtime_error(why != nullptr ? why : path.string() + ": cannot be loaded");
  }
  // Never dlclose'd: the module's objects (and rosbag's plugin) live until the process ends.
  using Entry = const BagBackend* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, "bioloc_rosbag_backend"));
  if (entry == nullptr) throw std::runtime_error(path.string() + ": no bioloc_rosbag_backend()");
  const BagBackend* backend = entry();
  if (backend->interface_version != kBagBackendInterface ||
      std::string(backend->bioloc_version) != BIOLOC_VERSION) {
    throw std::runtime_error(path.string() + " is bioloc " + backend->bioloc_version +
                             "'s (interface " + std::to_string(backend->interface_version) +
                             "), not this bioloc " + BIOLOC_VERSION + "'s (interface " +
                             std::to_string(kBagBackendInterface) + ")");
  }
  return *backend;
}

#endif

}  // namespace

const BagBackend& bagBackend(const fs::path& bag) {
#if BIOLOC_ROSBAG_MODULE
  // Loaded once; a failure is reported for every bag, as it does not go away.
  static std::once_flag once;
  static const BagBackend* backend = nullptr;
  static std::string failure;
  std::call_once(once, [] {
    const fs::path path = modulePath();
    try {
      backend = &loadModule(path);
    } catch (const std::exception& e) {
      failure = e.what();
    }
  });
  if (backend == nullptr) {
    throw InputError(bag.string(), "cannot read ROS bags: the bag backend does not load (" +
                                       failure +
                                       "); reinstall bioloc, or point "
                                       "BIOLOC_ROSBAG_BACKEND at its libbioloc_rosbag.so");
  }
  return *backend;
#else
  (void)bag;
  return *bioloc_rosbag_backend();
#endif
}

}  // namespace bioloc::detail
