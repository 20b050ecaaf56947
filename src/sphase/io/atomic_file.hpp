#pragma once
// Crash-safe file output: every output file (VTK, PVD, CSV, checkpoints) is written to a
// temporary sibling and renamed over the target, so a reader never sees a half-written file
// and an interrupted run never leaves a truncated one behind.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace sphase::io {

/// Streams `writer`'s output into `path` + ".tmp." + pid, flushes and checks the stream, then
/// renames it over `path`. Missing parent directories are created. Throws sphase::Error naming
/// the file on any failure (the temporary file is removed; the old target is left untouched).
void write_file_atomic(const std::filesystem::path& path,
                       const std::function<void(std::ostream&)>& writer);

/// Same, for content that is already in memory.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace sphase::io
