#pragma once

// The files the running command reads, so that none of its outputs can replace one.

#include <filesystem>

namespace bioloc::io {

/// @brief Records that the running command reads `path`. An output that resolves to the
/// same file (same device and inode, through any symlink or hard link) is refused.
/// A path that does not exist is ignored: there is nothing to protect.
void noteInput(const std::filesystem::path& path);

/// @brief Whether `path`, followed through symlinks, is a file given to noteInput.
[[nodiscard]] bool isNotedInput(const std::filesystem::path& path);

/// @brief Forgets every noted input (between the commands of one process, such as the
/// calls of the Python module or of a test).
void forgetInputs();

}  // namespace bioloc::io
