// An Imf::OStream over a FILE* (an AtomicFile's), for OpenEXR writers.
//
// OpenEXR's own file stream swallows errors: ~OutputFile writes the line
// offset table and ignores a failure doing so, and its std::ofstream never
// reports a failed final flush. Through this stream every failure is recorded
// (error()) and thrown as Iex::IoExc, so the writer can report it, and the
// AtomicFile's commit (fflush + fsync) sees the rest.
#pragma once

#include <OpenEXR/Iex.h>
#include <OpenEXR/ImfIO.h>
#include <sys/types.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace noisegen::io {

class ExrFileStream final : public Imf::OStream {
 public:
  ExrFileStream(std::FILE* file, const std::string& name)
      : Imf::OStream(name.c_str()), file_(file) {}

  void write(const char c[], int n) override {
    const auto size = static_cast<std::size_t>(n);
    if (std::fwrite(c, 1, size, file_) != size) fail();
    position_ += size;
  }
  // Never throws: ~OutputFile calls it outside its try block. The position is
  // tracked here, so no system call can fail.
  std::uint64_t tellp() override { return position_; }
  void seekp(std::uint64_t pos) override {
    if (::fseeko(file_, static_cast<off_t>(pos), SEEK_SET) != 0) fail();
    position_ = pos;
  }

  // errno of the first failure, 0 if none.
  int error() const { return error_; }

 private:
  [[noreturn]] void fail() {
    const int error = errno != 0 ? errno : EIO;
    if (error_ == 0) error_ = error;
    throw Iex::IoExc(std::strerror(error));
  }

  std::FILE* file_;
  std::uint64_t position_ = 0;
  int error_ = 0;
};

}  // namespace noisegen::io
