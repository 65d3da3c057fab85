#include "io/atlas_writer.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace noisegen::io {
namespace {

class AtlasWriter final : public ImageWriter {
 public:
  AtlasWriter(const ImageDesc& desc, int columns, int rows, std::unique_ptr<ImageWriter> inner)
      : desc_(desc), columns_(columns), rows_(rows), inner_(std::move(inner)) {
    channels_ = desc.channels.size();
    atlasRowValues_ = std::size_t(columns) * std::size_t(desc.width) * channels_;
    band_.assign(atlasRowValues_ * std::size_t(desc.height), 0.0f);
  }

  Status writeRows(int y, int rows, const float* pixels) override {
    if (y != next_ || rows <= 0 || rows > desc_.totalRows() - y) {
      return runtimeError("atlas: band at row " + std::to_string(y) + " of " +
                          std::to_string(rows) + " rows is out of order (expected row " +
                          std::to_string(next_) + ")");
    }
    const std::size_t sliceRowValues = std::size_t(desc_.width) * channels_;
    for (int r = 0; r < rows; ++r) {
      const int row = y + r;
      const int slice = row / desc_.height;
      const int inSlice = row % desc_.height;
      const int column = slice % columns_;
      std::memcpy(band_.data() + std::size_t(inSlice) * atlasRowValues_ +
                      std::size_t(column) * sliceRowValues,
                  pixels + std::size_t(r) * sliceRowValues, sliceRowValues * sizeof(float));
      const bool lastOfTileRow = column == columns_ - 1 || slice == desc_.depth - 1;
      if (inSlice == desc_.height - 1 && lastOfTileRow) NG_TRY(flush());
    }
    next_ = y + rows;
    return okStatus();
  }

  Status finish() override {
    if (next_ != desc_.totalRows()) {
      return runtimeError("atlas: only " + std::to_string(next_) + " of " +
                          std::to_string(desc_.totalRows()) + " rows were written");
    }
    // Rows of tiles past the last slice are empty.
    while (flushedTileRows_ < rows_) NG_TRY(flush());
    return inner_->finish();
  }

 private:
  Status flush() {
    NG_TRY(inner_->writeRows(flushedTileRows_ * desc_.height, desc_.height, band_.data()));
    ++flushedTileRows_;
    std::fill(band_.begin(), band_.end(), 0.0f);
    return okStatus();
  }

  ImageDesc desc_;
  int columns_;
  int rows_;
  std::unique_ptr<ImageWriter> inner_;
  std::size_t channels_ = 1;
  std::size_t atlasRowValues_ = 0;
  std::vector<float> band_;  // one row of tiles
  int next_ = 0;
  int flushedTileRows_ = 0;
};

}  // namespace

Result<std::unique_ptr<ImageWriter>> openAtlasWriter(const std::filesystem::path& path,
                                                     const ImageDesc& desc, int columns, int rows) {
  if (columns < 1 || rows < 1 || static_cast<long long>(columns) * rows < desc.depth) {
    return usageError("cannot write '" + path.string() + "': an atlas of " +
                      std::to_string(columns) + "x" + std::to_string(rows) + " tiles cannot hold " +
                      std::to_string(desc.depth) + " slices");
  }
  ImageDesc image = desc;
  image.width = desc.width * columns;
  image.height = desc.height * rows;
  image.depth = 1;
  if (static_cast<long long>(desc.width) * columns > (1LL << 31) - 1) {
    return usageError("cannot write '" + path.string() + "': the atlas would be too wide");
  }
  auto inner = openImageWriter(path, image);
  if (!inner) return inner.error();
  return std::unique_ptr<ImageWriter>(
      std::make_unique<AtlasWriter>(desc, columns, rows, std::move(*inner)));
}

}  // namespace noisegen::io
