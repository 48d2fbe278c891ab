#pragma once

// Internal: names of bioloc's hidden temp entries, `.NAME.bioloc-PID-N`, beside a target.

#include <filesystem>
#include <string>

namespace bioloc::io::detail {

/// @brief A fresh hidden name for a temp entry beside `target`, unique in this process.
std::filesystem::path tempSibling(const std::filesystem::path& target);

/// @brief Removes the temp entries beside `target` left by bioloc processes that no longer
/// run (killed with SIGKILL): the only leftovers a signal handler cannot clean.
void removeStaleTempSiblings(const std::filesystem::path& target);

/// @brief Records that `staging` stands for the output directory `target` until
/// forgetStaging(staging), so that errors name the files as the user knows them.
void rememberStaging(const std::filesystem::path& staging, const std::filesystem::path& target);
/// @brief Ends rememberStaging.
void forgetStaging(const std::filesystem::path& staging);
/// @brief `path` with a remembered staging directory replaced by its target.
std::filesystem::path shownPath(const std::filesystem::path& path);

/// @brief fsync()s a directory, so a rename in it survives a power cut.
void syncDirectory(const std::filesystem::path& dir);

}  // namespace bioloc::io::detail
