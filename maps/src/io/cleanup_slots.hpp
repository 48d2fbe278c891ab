#pragma once

// Internal: the temp files and staging directories a signal handler must remove.

#include <filesystem>

namespace bioloc::io::detail {

/// @brief What a cleanup slot holds.
enum class CleanupKind { kFile, kDirectory };

/// @brief Registers a path for removal on SIGINT/SIGTERM/SIGHUP; returns the slot, or -1
/// when all slots are taken (the path is then only removed by its owner's destructor).
int registerCleanup(const std::filesystem::path& path, CleanupKind kind);

/// @brief Frees a slot (the path was committed or removed by its owner). -1 is ignored.
void releaseCleanup(int slot);

/// @brief Removes every registered path; async-signal-safe (system calls only).
void removeRegisteredPaths() noexcept;

}  // namespace bioloc::io::detail
