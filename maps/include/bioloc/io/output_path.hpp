#pragma once

// The checks every output path passes before bioloc writes it, and before heavy work.

#include <filesystem>

namespace bioloc::io {

/// @brief Checks that `target` can become a regular file written by bioloc, and returns
/// the file to replace: `target` itself, or the file a symlink at `target` points to (the
/// symlink stays).
///
/// Throws OutputPathError, naming the path, when the target (after symlinks) is an input
/// noted with noteInput, a directory, a device, a FIFO or a socket, a dangling symlink, or
/// when its directory does not exist or cannot be written.
std::filesystem::path checkOutputFile(const std::filesystem::path& target);

/// @brief Checks that `target` can become a directory written by bioloc (OutputDirectory)
/// and returns the directory to replace (a symlink at `target` is followed).
///
/// Throws OutputPathError when `target` exists and is not a directory, when it is an input
/// noted with noteInput, or when neither it nor its nearest existing ancestor is a writable
/// directory. Missing parents are created only when the output is committed.
std::filesystem::path checkOutputDirectoryPath(const std::filesystem::path& target);

}  // namespace bioloc::io
