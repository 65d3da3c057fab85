// EXR through OpenEXR's C++ API, one writePixels() per band.
//
// OpenEXR writes through io/exr_file_stream.h over the AtomicFile's FILE*
// rather than opening the temporary path itself, so every failure surfaces in
// finish() (the header says why).
#include <Imath/half.h>
#include <OpenEXR/Iex.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "io/atomic_file.h"
#include "io/band_writer.h"
#include "io/exr_file_stream.h"

namespace noisegen::io {
namespace {

Imf::Compression exrCompression(ExrCompression compression) {
  switch (compression) {
    case ExrCompression::none:
      break;
    case ExrCompression::rle:
      return Imf::RLE_COMPRESSION;
    case ExrCompression::zips:
      return Imf::ZIPS_COMPRESSION;
    case ExrCompression::zip:
      return Imf::ZIP_COMPRESSION;
    case ExrCompression::piz:
      return Imf::PIZ_COMPRESSION;
    case ExrCompression::pxr24:
      return Imf::PXR24_COMPRESSION;
    case ExrCompression::b44:
      return Imf::B44_COMPRESSION;
    case ExrCompression::dwaa:
      return Imf::DWAA_COMPRESSION;
    case ExrCompression::dwab:
      return Imf::DWAB_COMPRESSION;
  }
  return Imf::NO_COMPRESSION;
}

// Compressed files are compressed by OpenEXR's worker threads, one line
// buffer each (writePixels() gets a whole band), so ZIP costs a fraction of
// its single-threaded time; uncompressed files need no threads.
void useExrThreads() {
  static const bool started = [] {
    Imf::setGlobalThreadCount(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
    return true;
  }();
  (void)started;
}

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
    const bool half = desc().encoding.half;
    // HALF channels take a half frame buffer: the band is rounded to half
    // (to nearest, Imath's conversion) once, here.
    const void* base = pixels;
    if (half) {
      const std::size_t count = channels * static_cast<std::size_t>(desc().width) * rows;
      halves_.resize(count);
      for (std::size_t i = 0; i < count; ++i) halves_[i] = Imath::half(pixels[i]);
      base = halves_.data();
    }
    const std::size_t sampleBytes = half ? sizeof(Imath::half) : sizeof(float);
    const std::size_t xStride = channels * sampleBytes;
    const std::size_t yStride = xStride * static_cast<std::size_t>(desc().width);
    try {
      Imf::FrameBuffer frame;
      for (std::size_t c = 0; c < channels; ++c) {
        // Slice::Make offsets the base so that the band's first row is row y.
        frame.insert(desc().channels[c],
                     Imf::Slice::Make(half ? Imf::HALF : Imf::FLOAT,
                                      static_cast<const char*>(base) + c * sampleBytes,
                                      Imath::V2i(0, y), desc().width, rows, xStride, yStride));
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
  std::vector<Imath::half> halves_;  // a band as half, for HALF channels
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
    // A volume is one tall image (slice z at rows z * height ...).
    Imf::Header header(desc.width, desc.totalRows());
    header.compression() = exrCompression(desc.encoding.compression);
    if (desc.encoding.compression != ExrCompression::none) useExrThreads();
    const Imf::PixelType type = desc.encoding.half ? Imf::HALF : Imf::FLOAT;
    for (const std::string& name : desc.channels) {
      header.channels().insert(name, Imf::Channel(type));
    }
    for (const auto& [key, value] : desc.attributes) {
      header.insert(key, Imf::StringAttribute(value));
    }
    state->output = std::make_unique<Imf::OutputFile>(state->stream, header);
  } catch (const std::exception& e) {
    return runtimeError("cannot write '" + path.string() + "': " + e.what());
  }
  return std::unique_ptr<ImageWriter>(std::make_unique<ExrWriter>(path, desc, std::move(state)));
}

}  // namespace noisegen::io
