// Shared by the format writers (internal to src/io): checks that bands arrive
// in order and cover every row once, so each format only encodes.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "io/image_writer.h"
#include "util/result.h"

namespace noisegen::io {

class BandWriter : public ImageWriter {
 public:
  Status writeRows(int y, int rows, const float* pixels) final;
  Status finish() final;

 protected:
  BandWriter(std::filesystem::path path, ImageDesc desc);

  // Called with a validated band: rows [y, y + rows) of the image's
  // totalRows().
  virtual Status encodeRows(int y, int rows, const float* pixels) = 0;
  // Called once every row is encoded: completes and commits the file.
  virtual Status complete() = 0;
  // Called after any failure: drops the temporary file now rather than at
  // destruction, so a failed writer leaves nothing behind while it lives.
  virtual void abandon() = 0;

  const ImageDesc& desc() const { return desc_; }
  const std::filesystem::path& path() const { return path_; }
  // "cannot write '<path>': <why>", the one shape of every writer failure.
  Error failure(const std::string& why) const;

 private:
  Status fail(Error error);

  std::filesystem::path path_;
  ImageDesc desc_;
  int nextRow_ = 0;
  bool closed_ = false;  // finished or failed: later calls fail
};

// One per format; openImageWriter() has validated path and desc.
Result<std::unique_ptr<ImageWriter>> openExrWriter(const std::filesystem::path& path,
                                                   const ImageDesc& desc);
Result<std::unique_ptr<ImageWriter>> openPngWriter(const std::filesystem::path& path,
                                                   const ImageDesc& desc);
Result<std::unique_ptr<ImageWriter>> openNpyWriter(const std::filesystem::path& path,
                                                   const ImageDesc& desc);
Result<std::unique_ptr<ImageWriter>> openKtx2Writer(const std::filesystem::path& path,
                                                    const ImageDesc& desc);

}  // namespace noisegen::io
