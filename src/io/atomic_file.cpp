#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <utility>

#include "io/temporaries.h"
#include "util/error_text.h"

namespace noisegen::io {
namespace {

namespace fs = std::filesystem;

thread_local OutputTransaction* currentTransaction = nullptr;

Error fileError(const fs::path& path, int error) {
  return runtimeError("cannot write '" + path.string() + "': " + std::strerror(error));
}

// fsync through a fresh descriptor, for a temporary whose stream was closed
// by closeStream(): the data must be on disk before the rename publishes it.
bool syncPath(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool synced = ::fsync(fd) == 0;
  const int savedErrno = errno;
  ::close(fd);
  errno = savedErrno;
  return synced;
}

// The temporary's name: ".<name>.tmp-XXXXXX", the name shortened so the
// whole stays within NAME_MAX (a legal 255-byte output name must work).
std::string temporaryName(const std::string& name) {
  constexpr std::size_t kDecoration = 1 + 11;  // "." and ".tmp-XXXXXX"
  const std::size_t room = NAME_MAX - kDecoration;
  return "." + (name.size() <= room ? name : name.substr(0, room)) + ".tmp-XXXXXX";
}

// Where the bytes really go: a symbolic link's final target (the link
// stays a link), else the path itself. A dangling link gets its target
// created, as `cp` and shells' `>` do; a loop is refused.
Result<fs::path> followLinks(const fs::path& destination) {
  constexpr int kMaxLinks = 40;  // the kernel's own limit (ELOOP)
  fs::path path = destination;
  for (int hop = 0; hop < kMaxLinks; ++hop) {
    std::error_code error;
    if (!fs::is_symlink(path, error)) return path;
    const fs::path target = fs::read_symlink(path, error);
    if (error) return fileError(destination, error.value());
    path = target.is_absolute() ? target : path.parent_path() / target;
  }
  return fileError(destination, ELOOP);
}

Result<std::FILE*> openDirect(const fs::path& destination) {
  // O_NOCTTY: a terminal named as an output must not become our terminal.
  const int fd = ::open(destination.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return fileError(destination, errno);
  std::FILE* stream = ::fdopen(fd, "wb");
  if (stream == nullptr) {
    const int error = errno;
    ::close(fd);
    return fileError(destination, error);
  }
  return stream;
}

}  // namespace

Result<AtomicFile> AtomicFile::create(const fs::path& requested) {
  if (requested.filename().empty()) {
    return runtimeError("cannot write '" + requested.string() + "': no file name");
  }
  auto followed = followLinks(requested);
  if (!followed) return followed.error();
  const fs::path destination = *followed;
  struct stat info {};
  if (::stat(destination.c_str(), &info) == 0) {
    const std::string shown = "cannot write '" + requested.string() + "': ";
    if (S_ISDIR(info.st_mode)) return usageError(shown + "it is a directory");
    if (S_ISBLK(info.st_mode) || S_ISSOCK(info.st_mode)) {
      return usageError(shown + (S_ISBLK(info.st_mode) ? "a block device" : "a socket") +
                        "; outputs are regular files, character devices or FIFOs");
    }
    if (S_ISCHR(info.st_mode) || S_ISFIFO(info.st_mode)) {
      auto stream = openDirect(destination);
      if (!stream) return stream.error();
      return AtomicFile(destination, {}, *stream, true);
    }
  }
  // Same folder as the destination, so rename() stays on one filesystem and
  // is atomic; the leading dot hides the temporary from casual listings.
  std::string name = (destination.parent_path() / temporaryName(destination.filename())).string();
  const int fd = ::mkstemp(name.data());
  if (fd < 0) return fileError(requested, errno);
  // mkstemp creates 0600; outputs are ordinary files others may read.
  if (::fchmod(fd, 0644) != 0) {
    const int error = errno;
    ::close(fd);
    ::unlink(name.c_str());
    return fileError(requested, error);
  }
  std::FILE* stream = ::fdopen(fd, "wb");
  if (stream == nullptr) {
    const int error = errno;
    ::close(fd);
    ::unlink(name.c_str());
    return fileError(requested, error);
  }
  return AtomicFile(destination, fs::path(name), stream, false);
}

AtomicFile::AtomicFile(fs::path destination, fs::path temporary, std::FILE* stream, bool direct)
    : destination_(std::move(destination)),
      temporary_(std::move(temporary)),
      stream_(stream),
      direct_(direct),
      slot_(direct ? -1 : registerTemporary(temporary_.c_str())) {}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : destination_(std::move(other.destination_)),
      temporary_(std::exchange(other.temporary_, {})),
      stream_(std::exchange(other.stream_, nullptr)),
      direct_(other.direct_),
      committed_(std::exchange(other.committed_, true)),
      slot_(std::exchange(other.slot_, -1)) {}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
  if (this != &other) {
    discard();
    destination_ = std::move(other.destination_);
    temporary_ = std::exchange(other.temporary_, {});
    stream_ = std::exchange(other.stream_, nullptr);
    direct_ = other.direct_;
    committed_ = std::exchange(other.committed_, true);
    slot_ = std::exchange(other.slot_, -1);
  }
  return *this;
}

AtomicFile::~AtomicFile() { discard(); }

bool AtomicFile::seekable() const {
  return stream_ != nullptr && ::lseek(::fileno(stream_), 0, SEEK_CUR) >= 0;
}

void AtomicFile::discard() {
  if (stream_ != nullptr) {
    std::fclose(stream_);
    stream_ = nullptr;
  }
  if (!committed_ && !temporary_.empty()) ::unlink(temporary_.c_str());
  releaseTemporary(slot_);
  slot_ = -1;
  temporary_.clear();
  committed_ = true;
}

Status AtomicFile::write(std::string_view bytes) {
  if (stream_ == nullptr) {
    return runtimeError("cannot write '" + destination_.string() + "': file is closed");
  }
  if (bytes.empty()) return okStatus();
  if (std::fwrite(bytes.data(), 1, bytes.size(), stream_) != bytes.size()) {
    return fileError(destination_, errno);
  }
  return okStatus();
}

void AtomicFile::closeStream() {
  if (stream_ == nullptr) return;
  // Callers close before writing through the path, so nothing of theirs is
  // buffered here; commit() reopens the path to fsync what they wrote.
  std::fclose(stream_);
  stream_ = nullptr;
}

Status AtomicFile::complete() {
  if (committed_) {
    return runtimeError("cannot write '" + destination_.string() + "': already committed");
  }
  if (stream_ != nullptr) {
    std::FILE* stream = std::exchange(stream_, nullptr);
    // Each step can be the first to report a full disk or an I/O error. The
    // error flag catches a failed write whose caller (a library writing to
    // stream()) did not report it: glibc drops the buffer of a failed flush,
    // so a later fflush() would succeed on a file with a hole in it. A device
    // or FIFO cannot be synced (EINVAL), only flushed.
    int error = 0;
    if (std::ferror(stream) != 0) {
      error = EIO;  // the errno of that write is long gone
    } else if (std::fflush(stream) != 0 || (!direct_ && ::fsync(::fileno(stream)) != 0)) {
      error = errno;
    }
    if (std::fclose(stream) != 0 && error == 0) error = errno;
    if (error != 0) {
      const Error failure = fileError(destination_, error);
      discard();
      return failure;
    }
  } else if (!direct_ && !syncPath(temporary_)) {
    const Error failure = fileError(destination_, errno);
    discard();
    return failure;
  }
  return okStatus();
}

Status AtomicFile::publish() {
  if (!direct_ && ::rename(temporary_.c_str(), destination_.c_str()) != 0) {
    const Error failure = fileError(destination_, errno);
    discard();
    return failure;
  }
  committed_ = true;
  releaseTemporary(slot_);
  slot_ = -1;
  temporary_.clear();
  return okStatus();
}

Status AtomicFile::commit() {
  NG_TRY(complete());
  if (currentTransaction != nullptr && !direct_) {
    currentTransaction->completed_.push_back(std::move(*this));
    return okStatus();
  }
  return publish();
}

OutputTransaction::OutputTransaction() : outer_(currentTransaction) { currentTransaction = this; }

OutputTransaction::~OutputTransaction() {
  currentTransaction = outer_;
  completed_.clear();  // removes the temporaries of an unpublished transaction
}

Status OutputTransaction::publish() {
  currentTransaction = outer_;
  for (AtomicFile& file : completed_) NG_TRY(file.publish());
  completed_.clear();
  return okStatus();
}

Status writeFileAtomically(const fs::path& destination, std::string_view bytes) {
  auto file = AtomicFile::create(destination);
  if (!file) return file.error();
  NG_TRY(file->write(bytes));
  return file->commit();
}

Result<bool> writeFileIfChanged(const fs::path& destination, std::string_view bytes) {
  std::error_code ec;
  // Only a regular file is compared: reading a FIFO would wait for a writer.
  if (fs::is_regular_file(destination, ec) && fs::file_size(destination, ec) == bytes.size() &&
      !ec) {
    std::ifstream in(destination, std::ios::binary);
    const std::string existing{std::istreambuf_iterator<char>(in),
                               std::istreambuf_iterator<char>()};
    if (in && existing == bytes) return false;
  }
  NG_TRY(writeFileAtomically(destination, bytes));
  return true;
}

}  // namespace noisegen::io
