#include "io/image_writer.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <string>

#include "io/band_writer.h"
#include "util/error_text.h"

namespace noisegen::io {
namespace {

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
  const std::size_t count = desc.channels.size();
  if (format == ImageFormat::png && count != 1 && count != 3 && count != 4) {
    return usageError(where + "PNG takes 1, 3 or 4 channels, not " + std::to_string(count));
  }
  return okStatus();
}

}  // namespace

Status checkImageExtension(const std::string& path, std::string_view fieldName) {
  if (formatFromPath(path)) return okStatus();
  return usageError(field(fieldName) + " " + quoteToken(path) +
                    ": unknown extension (allowed: .exr, .png, .npy)");
}

std::optional<ImageFormat> formatFromPath(const std::filesystem::path& path) {
  const std::string extension = lowercase(path.extension().string());
  if (extension == ".exr") return ImageFormat::exr;
  if (extension == ".png") return ImageFormat::png;
  if (extension == ".npy") return ImageFormat::npy;
  return std::nullopt;
}

Result<std::unique_ptr<ImageWriter>> openImageWriter(const std::filesystem::path& path,
                                                     const ImageDesc& desc) {
  const auto format = formatFromPath(path);
  if (!format) {
    return usageError("cannot write '" + path.string() +
                      "': unknown image format (use .exr, .png or .npy)");
  }
  NG_TRY(validate(path, *format, desc));
  switch (*format) {
    case ImageFormat::exr:
      return openExrWriter(path, desc);
    case ImageFormat::png:
      return openPngWriter(path, desc);
    case ImageFormat::npy:
      return openNpyWriter(path, desc);
  }
  return runtimeError("cannot write '" + path.string() + "': unhandled image format");
}

}  // namespace noisegen::io
