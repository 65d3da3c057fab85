#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <utility>

namespace noisegen::io {
namespace {

namespace fs = std::filesystem;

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

}  // namespace

Result<AtomicFile> AtomicFile::create(const fs::path& destination) {
  if (destination.filename().empty()) {
    return runtimeError("cannot write '" + destination.string() + "': no file name");
  }
  // Caught here rather than at rename time, after a whole render was spent.
  std::error_code ec;
  if (fs::is_directory(destination, ec)) {
    return runtimeError("cannot write '" + destination.string() + "': it is a directory");
  }

  // Same folder as the destination, so rename() stays on one filesystem and
  // is atomic; the leading dot hides the temporary from casual listings.
  const fs::path temporary =
      destination.parent_path() / ("." + destination.filename().string() + ".tmp-XXXXXX");
  std::string name = temporary.string();
  const int fd = ::mkstemp(name.data());
  if (fd < 0) return fileError(destination, errno);

  // mkstemp creates 0600; outputs are ordinary files others may read.
  if (::fchmod(fd, 0644) != 0) {
    const int error = errno;
    ::close(fd);
    ::unlink(name.c_str());
    return fileError(destination, error);
  }
  std::FILE* stream = ::fdopen(fd, "wb");
  if (stream == nullptr) {
    const int error = errno;
    ::close(fd);
    ::unlink(name.c_str());
    return fileError(destination, error);
  }
  return AtomicFile(destination, fs::path(name), stream);
}

AtomicFile::AtomicFile(fs::path destination, fs::path temporary, std::FILE* stream)
    : destination_(std::move(destination)), temporary_(std::move(temporary)), stream_(stream) {}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : destination_(std::move(other.destination_)),
      temporary_(std::exchange(other.temporary_, {})),
      stream_(std::exchange(other.stream_, nullptr)),
      committed_(std::exchange(other.committed_, true)) {}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
  if (this != &other) {
    discard();
    destination_ = std::move(other.destination_);
    temporary_ = std::exchange(other.temporary_, {});
    stream_ = std::exchange(other.stream_, nullptr);
    committed_ = std::exchange(other.committed_, true);
  }
  return *this;
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() {
  if (stream_ != nullptr) {
    std::fclose(stream_);
    stream_ = nullptr;
  }
  if (!committed_ && !temporary_.empty()) ::unlink(temporary_.c_str());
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

Status AtomicFile::commit() {
  if (committed_ || temporary_.empty()) {
    return runtimeError("cannot write '" + destination_.string() + "': already committed");
  }
  if (stream_ != nullptr) {
    std::FILE* stream = std::exchange(stream_, nullptr);
    // Each step can be the first to report a full disk or an I/O error. The
    // error flag catches a failed write whose caller (a library writing to
    // stream()) did not report it: glibc drops the buffer of a failed flush,
    // so a later fflush() would succeed on a file with a hole in it.
    int error = 0;
    if (std::ferror(stream) != 0) {
      error = EIO;  // the errno of that write is long gone
    } else if (std::fflush(stream) != 0 || ::fsync(::fileno(stream)) != 0) {
      error = errno;
    }
    if (std::fclose(stream) != 0 && error == 0) error = errno;
    if (error != 0) {
      const Error failure = fileError(destination_, error);
      discard();
      return failure;
    }
  } else if (!syncPath(temporary_)) {
    const Error failure = fileError(destination_, errno);
    discard();
    return failure;
  }
  if (::rename(temporary_.c_str(), destination_.c_str()) != 0) {
    const Error failure = fileError(destination_, errno);
    discard();
    return failure;
  }
  committed_ = true;
  temporary_.clear();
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
  const auto size = fs::file_size(destination, ec);
  // A missing or unreadable file just gets written; writing reports any error.
  if (!ec && size == bytes.size()) {
    std::ifstream in(destination, std::ios::binary);
    const std::string existing{std::istreambuf_iterator<char>(in),
                               std::istreambuf_iterator<char>()};
    if (in && existing == bytes) return false;
  }
  NG_TRY(writeFileAtomically(destination, bytes));
  return true;
}

}  // namespace noisegen::io
