#include "io/image_writer.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <set>
#include <string>

#include "io/band_writer.h"
#include "util/error_text.h"

namespace noisegen::io {
namespace {

constexpr std::array kExrCompressions{
    ExrCompressionInfo{ExrCompression::none, "none", "no compression (the fastest to write)",
                       false},
    ExrCompressionInfo{ExrCompression::rle, "rle", "run-length encoding, lossless", false},
    ExrCompressionInfo{ExrCompression::zips, "zips", "zlib, one scanline at a time, lossless",
                       false},
    ExrCompressionInfo{ExrCompression::zip, "zip", "zlib, 16 scanlines at a time, lossless", false},
    ExrCompressionInfo{ExrCompression::piz, "piz", "wavelet + Huffman, lossless", false},
    ExrCompressionInfo{ExrCompression::pxr24, "pxr24",
                       "float32 rounded to 24 bits, then zlib (lossy for float32)", true},
    ExrCompressionInfo{ExrCompression::b44, "b44",
                       "4x4 blocks of half channels, fixed rate (lossy; float32 channels stay "
                       "uncompressed)",
                       true},
    ExrCompressionInfo{ExrCompression::dwaa, "dwaa", "DCT, 32 scanlines at a time (lossy)", true},
    ExrCompressionInfo{ExrCompression::dwab, "dwab", "DCT, 256 scanlines at a time (lossy)", true},
};

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// The caller's choices (format, size, channels) are usage errors, found
// before any file is created.
Status validate(const std::filesystem::path& path, ImageFormat format, const ImageDesc& desc) {
  const std::string where = "cannot write '" + path.string() + "': ";
  if (desc.width <= 0 || desc.height <= 0) {
    return usageError(where + "image size " + std::to_string(desc.width) + "x" +
                      std::to_string(desc.height) + " must be positive");
  }
  if (desc.channels.empty()) return usageError(where + "an image needs at least one channel");
  std::set<std::string> seen;
  for (const std::string& name : desc.channels) {
    if (name.empty()) return usageError(where + "channel names must not be empty");
    if (!seen.insert(name).second)
      return usageError(where + "channel '" + name + "' appears twice");
  }
  if (desc.depth <= 0) {
    return usageError(where + "a volume needs at least one slice, not " +
                      std::to_string(desc.depth));
  }
  const std::size_t count = desc.channels.size();
  if (format == ImageFormat::png && count != 1 && count != 3 && count != 4) {
    return usageError(where + "PNG takes 1, 3 or 4 channels, not " + std::to_string(count));
  }
  if (format == ImageFormat::ktx2 && count > 4) {
    return usageError(where + "a KTX2 texel holds at most 4 channels, not " +
                      std::to_string(count));
  }
  if ((format == ImageFormat::exr || format == ImageFormat::png) &&
      static_cast<long long>(desc.height) * desc.depth > (1LL << 31) - 1) {
    return usageError(where + "the image would be taller than 2^31 - 1 rows");
  }
  const int bits = desc.encoding.bitDepth;
  if (bits != 0 && bits != 8 && bits != 16) {
    return usageError(where + "integer codes have 8 or 16 bits, not " + std::to_string(bits));
  }
  if (!(desc.encoding.rangeMax > desc.encoding.rangeMin)) {
    return usageError(where + "the range's maximum must be above its minimum");
  }
  return okStatus();
}

}  // namespace

Status checkImageExtension(const std::string& path, std::string_view fieldName) {
  if (formatFromPath(path)) return okStatus();
  return usageError(field(fieldName) + " " + quoteToken(path) +
                    ": unknown extension (allowed: .exr, .png, .npy, .ktx2)");
}

std::span<const ExrCompressionInfo> exrCompressions() { return kExrCompressions; }

std::optional<ImageFormat> formatFromPath(const std::filesystem::path& path) {
  const std::string extension = lowercase(path.extension().string());
  if (extension == ".exr") return ImageFormat::exr;
  if (extension == ".png") return ImageFormat::png;
  if (extension == ".npy") return ImageFormat::npy;
  if (extension == ".ktx2") return ImageFormat::ktx2;
  return std::nullopt;
}

Result<std::unique_ptr<ImageWriter>> openImageWriter(const std::filesystem::path& path,
                                                     const ImageDesc& desc) {
  const auto format = formatFromPath(path);
  if (!format) {
    return usageError("cannot write '" + path.string() +
                      "': unknown image format (use .exr, .png, .npy or .ktx2)");
  }
  NG_TRY(validate(path, *format, desc));
  switch (*format) {
    case ImageFormat::exr:
      return openExrWriter(path, desc);
    case ImageFormat::png:
      return openPngWriter(path, desc);
    case ImageFormat::npy:
      return openNpyWriter(path, desc);
    case ImageFormat::ktx2:
      return openKtx2Writer(path, desc);
  }
  return runtimeError("cannot write '" + path.string() + "': unhandled image format");
}

}  // namespace noisegen::io
