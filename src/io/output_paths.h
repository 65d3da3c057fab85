// Checks on the output paths of a request, made before any work so a bad
// path is bad usage (exit 2) naming its field, not a failure after minutes
// of rendering.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "util/result.h"

namespace noisegen::io {

// The path's folder exists and is writable, and the path is not a folder.
// "-" (stdout) passes.
Status checkOutputPath(const std::string& path, std::string_view fieldName);

// For formats written with seeks (EXR): the path is not a FIFO or socket.
// (A terminal is found when it is opened.)
Status checkSeekableOutput(const std::string& path, std::string_view fieldName);

// One output named by its field, for checkDistinctOutputs().
struct NamedOutput {
  std::string path;
  std::string fieldName;
};

// No two outputs name the same file: compared by their resolved paths
// (a.spv and ./a.spv are one file), and by device and inode when the file
// exists (hard links, symlinks). "-" is not a file, and a character device
// (/dev/null) may take several outputs: it is written, never replaced.
Status checkDistinctOutputs(const std::vector<NamedOutput>& outputs);

}  // namespace noisegen::io
