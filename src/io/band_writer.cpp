#include "io/band_writer.h"

#include <utility>

namespace noisegen::io {

BandWriter::BandWriter(std::filesystem::path path, ImageDesc desc)
    : path_(std::move(path)), desc_(std::move(desc)) {}

Error BandWriter::failure(const std::string& why) const {
  return runtimeError("cannot write '" + path_.string() + "': " + why);
}

Status BandWriter::fail(Error error) {
  closed_ = true;
  abandon();
  return error;
}

Status BandWriter::writeRows(int y, int rows, const float* pixels) {
  if (closed_) return failure("the writer is already finished or has failed");
  if (y != nextRow_) {
    return fail(failure("band at row " + std::to_string(y) + " is out of order; expected row " +
                        std::to_string(nextRow_)));
  }
  if (rows <= 0 || rows > desc_.totalRows() - y) {
    return fail(failure("band of " + std::to_string(rows) + " rows at row " + std::to_string(y) +
                        " does not fit an image of " + std::to_string(desc_.totalRows()) +
                        " rows"));
  }
  if (pixels == nullptr) return fail(failure("band has no pixels"));
  auto encoded = encodeRows(y, rows, pixels);
  if (!encoded) return fail(encoded.error());
  nextRow_ = y + rows;
  return okStatus();
}

Status BandWriter::finish() {
  if (closed_) return failure("the writer is already finished or has failed");
  if (nextRow_ != desc_.totalRows()) {
    return fail(failure("only " + std::to_string(nextRow_) + " of " +
                        std::to_string(desc_.totalRows()) + " rows were written"));
  }
  auto completed = complete();
  if (!completed) return fail(completed.error());
  closed_ = true;
  return okStatus();
}

}  // namespace noisegen::io
