// An output file that readers see either as it was or complete, never in
// part. What the destination is decides how (docs/cli.md, "Outputs"):
//   - a regular file, or none yet: a temporary "<dir>/.<name>.tmp-XXXXXX" in
//     the same folder, renamed onto it on commit();
//   - a symbolic link: followed; its target is replaced the same way and the
//     link stays;
//   - a character device or FIFO (/dev/null, a pipe): written directly, as
//     cp or make would; nothing is renamed, so the device stays a device;
//   - a block device, socket or folder: refused (usage error).
// Destroyed uncommitted, it removes its temporary; a signal removes it too
// (io/temporaries.h).
#pragma once

#include <cstdio>
#include <filesystem>
#include <string_view>
#include <vector>

#include "util/result.h"

namespace noisegen::io {

class AtomicFile {
 public:
  // The error names the path and errno text.
  static Result<AtomicFile> create(const std::filesystem::path& destination);

  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&& other) noexcept;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  std::FILE* stream() const { return stream_; }
  const std::filesystem::path& temporaryPath() const { return temporary_; }
  const std::filesystem::path& destination() const { return destination_; }
  // True when the bytes go straight to a device or FIFO.
  bool direct() const { return direct_; }
  // Whether the stream can seek (not a FIFO or terminal): EXR needs it.
  bool seekable() const;

  Status write(std::string_view bytes);
  // For writers that open the temporary path themselves: closes the stream
  // but keeps the temporary for commit() / cleanup.
  void closeStream();
  // Flushes, syncs and closes, then renames onto the destination; inside an
  // OutputTransaction the rename waits for the transaction's publish().
  Status commit();

 private:
  friend class OutputTransaction;
  AtomicFile(std::filesystem::path destination, std::filesystem::path temporary, std::FILE* stream,
             bool direct);
  Status complete();
  Status publish();
  void discard();

  std::filesystem::path destination_;  // the file renamed onto (a link's target)
  std::filesystem::path temporary_;    // empty when direct
  std::FILE* stream_ = nullptr;
  bool direct_ = false;
  bool committed_ = false;
  int slot_ = -1;  // io/temporaries.h
};

// Several outputs as one: while a transaction lives on this thread, every
// AtomicFile's commit() completes its file (written, flushed, synced) but
// leaves the rename to publish(), which renames them all. A transaction
// destroyed before publish() removes every completed temporary, so a command
// that writes several files changes all of them or none.
class OutputTransaction {
 public:
  OutputTransaction();
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;

  // Renames every completed file into place, in the order they completed.
  Status publish();

 private:
  friend class AtomicFile;
  OutputTransaction* outer_;
  std::vector<AtomicFile> completed_;
};

// Writes the whole content atomically.
Status writeFileAtomically(const std::filesystem::path& destination, std::string_view bytes);

// Writes only when the content differs from what is there, so the file's
// modification time stays when nothing changed (a device or FIFO is always
// written, never read). Returns true when written.
Result<bool> writeFileIfChanged(const std::filesystem::path& destination, std::string_view bytes);

}  // namespace noisegen::io
