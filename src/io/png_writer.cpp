// PNG through libpng, one png_write_row() per row.
//
// libpng reports errors by longjmp() to the last setjmp(). Every call into
// libpng that can fail goes through one of the small guard functions below,
// whose frames hold no C++ objects, so a longjmp never skips a destructor.
#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "io/atomic_file.h"
#include "io/band_writer.h"
#include "io/codes.h"

namespace noisegen::io {
namespace {

// Where the error callback leaves libpng's message: a fixed buffer, because
// the callback must not throw or allocate on its way to longjmp.
struct PngErrorSink {
  char message[256] = "unknown libpng error";
};

void onPngError(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", message);
  png_longjmp(png, 1);
}

// The library never prints; warnings are not failures.
void onPngWarning(png_structp, png_const_charp) {}

void onPngWrite(png_structp png, png_bytep data, std::size_t length) {
  auto* file = static_cast<std::FILE*>(png_get_io_ptr(png));
  if (std::fwrite(data, 1, length, file) != length) png_error(png, std::strerror(errno));
}

// AtomicFile::commit() flushes and fsyncs.
void onPngFlush(png_structp) {}

// Owns the write and info structs.
class PngHandle {
 public:
  explicit PngHandle(PngErrorSink* sink)
      : png_(png_create_write_struct(PNG_LIBPNG_VER_STRING, sink, onPngError, onPngWarning)),
        info_(png_ != nullptr ? png_create_info_struct(png_) : nullptr) {}
  PngHandle(const PngHandle&) = delete;
  PngHandle& operator=(const PngHandle&) = delete;
  ~PngHandle() { png_destroy_write_struct(&png_, &info_); }

  bool ok() const { return info_ != nullptr; }
  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  png_structp png_;
  png_infop info_;
};

struct PngHeader {
  png_uint_32 width;
  png_uint_32 height;
  int bitDepth;
  int colorType;
  bool srgb;
  png_text* text;  // tEXt chunks, `textCount` of them
  int textCount;
};

bool guardedWriteHeader(png_structp png, png_infop info, std::FILE* file, const PngHeader& header) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, file, onPngWrite, onPngFlush);
  // The default limits (1,000,000 pixels a side) guard readers, not writers.
  png_set_user_limits(png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
  png_set_IHDR(png, info, header.width, header.height, header.bitDepth, header.colorType,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // A colour is sRGB-encoded: the sRGB chunk (with the gAMA and cHRM that
  // the PNG specification recommends beside it) says so. Data (noise values,
  // normals) has none, so readers take the codes as they are.
  if (header.srgb) png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  if (header.textCount > 0) png_set_text(png, info, header.text, header.textCount);
  // No tIME chunk is ever set, so equal input gives equal bytes.
  png_write_info(png, info);
  return true;
}

bool guardedWriteRow(png_structp png, png_const_bytep row) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_write_row(png, row);
  return true;
}

bool guardedWriteEnd(png_structp png) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_write_end(png, nullptr);
  return true;
}

int colorTypeFor(std::size_t channels) {
  switch (channels) {
    case 1:
      return PNG_COLOR_TYPE_GRAY;
    case 3:
      return PNG_COLOR_TYPE_RGB;
    default:
      return PNG_COLOR_TYPE_RGBA;
  }
}

// Declared in creation order; destruction runs png, sink, file.
struct PngState {
  explicit PngState(AtomicFile f) : file(std::move(f)), handle(&sink) {}
  AtomicFile file;
  PngErrorSink sink;
  PngHandle handle;
  std::vector<png_byte> row;
  int bits = 8;
};

class PngWriter final : public BandWriter {
 public:
  PngWriter(const std::filesystem::path& path, const ImageDesc& desc,
            std::unique_ptr<PngState> state)
      : BandWriter(path, desc), state_(std::move(state)) {}

 private:
  Status encodeRows(int, int rows, const float* pixels) override {
    std::vector<png_byte>& row = state_->row;
    const int bits = state_->bits;
    const std::size_t samples = row.size() / static_cast<std::size_t>(bits / 8);
    const Encoding& encoding = desc().encoding;
    for (int r = 0; r < rows; ++r) {
      const float* source = pixels + static_cast<std::size_t>(r) * samples;
      for (std::size_t i = 0; i < samples; ++i) {
        const std::uint32_t code = integerCode(source[i], encoding, bits);
        if (bits == 16) {
          // PNG stores 16-bit samples most significant byte first.
          row[2 * i] = static_cast<png_byte>(code >> 8);
          row[2 * i + 1] = static_cast<png_byte>(code & 0xff);
        } else {
          row[i] = static_cast<png_byte>(code);
        }
      }
      if (!guardedWriteRow(state_->handle.png(), row.data())) return failure(state_->sink.message);
    }
    return okStatus();
  }

  Status complete() override {
    if (!guardedWriteEnd(state_->handle.png())) return failure(state_->sink.message);
    return state_->file.commit();
  }

  void abandon() override { state_.reset(); }

  std::unique_ptr<PngState> state_;
};

}  // namespace

Result<std::unique_ptr<ImageWriter>> openPngWriter(const std::filesystem::path& path,
                                                   const ImageDesc& desc) {
  auto file = AtomicFile::create(path);
  if (!file) return file.error();
  auto state = std::make_unique<PngState>(std::move(*file));
  const auto fail = [&](const char* why) {
    return runtimeError("cannot write '" + path.string() + "': " + why);
  };
  if (!state->handle.ok()) return fail("libpng could not allocate its structures");
  const std::size_t channels = desc.channels.size();
  state->bits = desc.encoding.bitDepth == 16 ? 16 : 8;
  // libpng copies the text in png_set_text(); these only need to outlive it.
  std::vector<std::string> keys, values;
  std::vector<png_text> text;
  for (const auto& [key, value] : desc.attributes) {
    keys.push_back(key.substr(0, 79));  // PNG keywords are 1 to 79 bytes
    values.push_back(value);
  }
  for (std::size_t i = 0; i < keys.size(); ++i) {
    png_text entry{};
    entry.compression = PNG_TEXT_COMPRESSION_NONE;
    entry.key = keys[i].data();
    entry.text = values[i].data();
    entry.text_length = values[i].size();
    text.push_back(entry);
  }
  const PngHeader header{static_cast<png_uint_32>(desc.width),
                         static_cast<png_uint_32>(desc.totalRows()),
                         state->bits,
                         colorTypeFor(channels),
                         desc.encoding.srgb,
                         text.data(),
                         static_cast<int>(text.size())};
  if (!guardedWriteHeader(state->handle.png(), state->handle.info(), state->file.stream(),
                          header)) {
    return fail(state->sink.message);
  }
  state->row.resize(static_cast<std::size_t>(desc.width) * channels *
                    static_cast<std::size_t>(state->bits / 8));
  return std::unique_ptr<ImageWriter>(std::make_unique<PngWriter>(path, desc, std::move(state)));
}

}  // namespace noisegen::io
