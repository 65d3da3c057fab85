#include "io/output_paths.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "util/error_text.h"

namespace noisegen::io {
namespace {

namespace fs = std::filesystem;

// The path as the file system resolves it: symlinks of existing parts
// followed, "." and ".." removed.
fs::path resolved(const std::string& path) {
  std::error_code error;
  fs::path out = fs::weakly_canonical(fs::absolute(path, error), error);
  return error ? fs::path(path).lexically_normal() : out;
}

}  // namespace

Status checkOutputPath(const std::string& path, std::string_view fieldName) {
  if (path == "-") return okStatus();
  const std::string shown = field(fieldName) + " " + quoteToken(path);
  if (path.empty()) return usageError(field(fieldName) + ": the path is empty");
  const fs::path destination(path);
  const fs::path folder = destination.has_parent_path() ? destination.parent_path() : fs::path(".");
  std::error_code error;
  if (fs::is_directory(destination, error)) return usageError(shown + ": is a directory");
  if (!fs::is_directory(folder, error)) {
    return usageError(shown + ": folder " + quoteToken(folder.string()) + " does not exist");
  }
  if (access(folder.c_str(), W_OK) != 0) {
    return usageError(shown + ": folder " + quoteToken(folder.string()) + " is not writable");
  }
  return okStatus();
}

Status checkSeekableOutput(const std::string& path, std::string_view fieldName) {
  struct stat info {};
  if (path == "-" || ::stat(path.c_str(), &info) != 0) return okStatus();
  if (S_ISFIFO(info.st_mode) || S_ISSOCK(info.st_mode)) {
    return usageError(field(fieldName) + " " + quoteToken(path) +
                      ": EXR is written with seeks, which a FIFO cannot take");
  }
  return okStatus();
}

Status checkDistinctOutputs(const std::vector<NamedOutput>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i].path == "-") continue;
    struct stat first {};
    const bool firstExists = ::stat(outputs[i].path.c_str(), &first) == 0;
    if (firstExists && S_ISCHR(first.st_mode)) continue;
    for (std::size_t j = 0; j < i; ++j) {
      if (outputs[j].path == "-") continue;
      struct stat second {};
      const bool same = resolved(outputs[i].path) == resolved(outputs[j].path) ||
                        (firstExists && ::stat(outputs[j].path.c_str(), &second) == 0 &&
                         first.st_dev == second.st_dev && first.st_ino == second.st_ino);
      if (same) {
        return usageError(field(outputs[i].fieldName) + " " + quoteToken(outputs[i].path) +
                          ": the same file as " + field(outputs[j].fieldName) + " " +
                          quoteToken(outputs[j].path) + "; each output needs its own file");
      }
    }
  }
  return okStatus();
}

}  // namespace noisegen::io
