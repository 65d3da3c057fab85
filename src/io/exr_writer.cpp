// EXR through OpenEXR's C++ API, one writePixels() per band.
//
// OpenEXR writes through io/exr_file_stream.h over the AtomicFile's FILE*
// rather than opening the temporary path itself, so every failure surfaces in
// finish() (the header says why).
#include <OpenEXR/Iex.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfOutputFile.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <utility>

#include "io/atomic_file.h"
#include "io/band_writer.h"
#include "io/exr_file_stream.h"

namespace noisegen::io {
namespace {

// Declared in creation order; destruction runs output, stream, file.
struct ExrState {
  explicit ExrState(AtomicFile f)
      : file(std::move(f)), stream(file.stream(), file.destination().string()) {}
  AtomicFile file;
  ExrFileStream stream;
  std::unique_ptr<Imf::OutputFile> output;
};

class ExrWriter final : public BandWriter {
 public:
  ExrWriter(const std::filesystem::path& path, const ImageDesc& desc,
            std::unique_ptr<ExrState> state)
      : BandWriter(path, desc), state_(std::move(state)) {}

 private:
  Status encodeRows(int y, int rows, const float* pixels) override {
    const std::size_t channels = desc().channels.size();
    const std::size_t xStride = channels * sizeof(float);
    const std::size_t yStride = xStride * static_cast<std::size_t>(desc().width);
    try {
      Imf::FrameBuffer frame;
      for (std::size_t c = 0; c < channels; ++c) {
        // Slice::Make offsets the base so that the band's first row is row y.
        frame.insert(desc().channels[c], Imf::Slice::Make(Imf::FLOAT, pixels + c, Imath::V2i(0, y),
                                                          desc().width, rows, xStride, yStride));
      }
      state_->output->setFrameBuffer(frame);
      state_->output->writePixels(rows);
    } catch (const std::exception& e) {
      return failure(e.what());
    }
    return okStatus();
  }

  Status complete() override {
    // The line offset table is written by the destructor.
    state_->output.reset();
    if (const int error = state_->stream.error(); error != 0) return failure(std::strerror(error));
    return state_->file.commit();
  }

  void abandon() override { state_.reset(); }

  std::unique_ptr<ExrState> state_;
};

}  // namespace

Result<std::unique_ptr<ImageWriter>> openExrWriter(const std::filesystem::path& path,
                                                   const ImageDesc& desc) {
  auto file = AtomicFile::create(path);
  if (!file) return file.error();
  if (!file->seekable()) {
    return usageError("cannot write '" + path.string() +
                      "': EXR is written with seeks, which a FIFO or terminal cannot take");
  }
  auto state = std::make_unique<ExrState>(std::move(*file));
  try {
    // Header(width, height) holds only fixed attributes (windows, aspect,
    // line order): no dates or host names, so equal input gives equal bytes.
    Imf::Header header(desc.width, desc.height);
    header.compression() = Imf::NO_COMPRESSION;
    for (const std::string& name : desc.channels) {
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    }
    state->output = std::make_unique<Imf::OutputFile>(state->stream, header);
  } catch (const std::exception& e) {
    return runtimeError("cannot write '" + path.string() + "': " + e.what());
  }
  return std::unique_ptr<ImageWriter>(std::make_unique<ExrWriter>(path, desc, std::move(state)));
}

}  // namespace noisegen::io
