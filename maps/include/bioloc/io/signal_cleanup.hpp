#pragma once

// Removes bioloc's temp files and staging directories when the process is interrupted.

namespace bioloc::io {

/// @brief Installs SIGINT, SIGTERM and SIGHUP handlers that remove every temp file and
/// staging directory of the outputs being written, then let the signal end the process as
/// it would have (the exit status says which signal). Call once, early in main().
void installSignalCleanup();

}  // namespace bioloc::io
