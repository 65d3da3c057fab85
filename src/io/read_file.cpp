#include "io/read_file.h"

#include <sys/stat.h>

#include <fstream>

#include "util/error_text.h"

namespace noisegen::io {
namespace {

std::string megabytes(std::uint64_t bytes) {
  return bytes % (1u << 20) == 0 ? std::to_string(bytes >> 20) + " MiB"
                                 : std::to_string(bytes) + " bytes";
}

}  // namespace

Status checkInputFile(const std::filesystem::path& path, std::uint64_t maxBytes,
                      std::string_view fieldName) {
  const std::string shown = field(fieldName) + " " + quoteToken(path.string());
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return usageError(shown + ": cannot open file");
  if (S_ISDIR(info.st_mode)) return usageError(shown + ": is a directory, not a file");
  if (!S_ISREG(info.st_mode)) {
    return usageError(shown + ": not a regular file (a device or FIFO is not read)");
  }
  if (static_cast<std::uint64_t>(info.st_size) > maxBytes) {
    return usageError(shown + ": " + std::to_string(info.st_size) + " bytes, over the limit of " +
                      megabytes(maxBytes));
  }
  return okStatus();
}

Result<std::string> readBoundedFile(const std::filesystem::path& path, std::uint64_t maxBytes,
                                    std::string_view fieldName) {
  NG_TRY(checkInputFile(path, maxBytes, fieldName));
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return usageError(field(fieldName) + " " + quoteToken(path.string()) + ": cannot open file");
  }
  // At most one byte past the limit, in case the file grew since stat().
  std::string text(maxBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > maxBytes) {
    return usageError(field(fieldName) + " " + quoteToken(path.string()) + ": over the limit of " +
                      megabytes(maxBytes));
  }
  if (in.bad()) return runtimeError("cannot read '" + path.string() + "'");
  return text;
}

}  // namespace noisegen::io
