#pragma once

// A bag's record structure, checked before librosbag-storage is let near it.

#include <filesystem>

namespace bioloc::detail {

/// Checks every record length, offset and chunk size of a format 2.0 bag against the file,
/// reading only record headers and index entries.
/// @throws InputError naming the file and the byte offset: not a bag, another format
/// version, truncated, unindexed, corrupt.
void checkBagStructure(const std::filesystem::path& path);

}  // namespace bioloc::detail
