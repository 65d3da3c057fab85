// A file written under a temporary name in its destination folder and renamed
// into place on commit(). Destroyed uncommitted, it removes the temporary, so
// readers see either the previous file or the complete new one.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string_view>

#include "util/result.h"

namespace noisegen::io {

class AtomicFile {
 public:
  // Creates "<dir>/.<name>.tmp-XXXXXX". The error names the path and errno text.
  static Result<AtomicFile> create(const std::filesystem::path& destination);

  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&& other) noexcept;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  std::FILE* stream() const { return stream_; }
  const std::filesystem::path& temporaryPath() const { return temporary_; }
  const std::filesystem::path& destination() const { return destination_; }

  Status write(std::string_view bytes);
  // Flushes, closes and renames onto the destination.
  Status commit();

  // For writers (OpenEXR) that open the temporary path themselves: closes the
  // stream but keeps the temporary for commit() / cleanup.
  void closeStream();

 private:
  AtomicFile(std::filesystem::path destination, std::filesystem::path temporary, std::FILE* stream);
  void discard();

  std::filesystem::path destination_;
  std::filesystem::path temporary_;
  std::FILE* stream_ = nullptr;
  bool committed_ = false;
};

// Writes the whole content atomically.
Status writeFileAtomically(const std::filesystem::path& destination, std::string_view bytes);

// Writes only when the content differs from what is there, so the file's
// modification time stays when nothing changed. Returns true when written.
Result<bool> writeFileIfChanged(const std::filesystem::path& destination, std::string_view bytes);

}  // namespace noisegen::io
