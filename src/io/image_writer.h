// Streaming image writers: rows arrive in bands, in order, so a render of any
// size needs only one band in memory. Every writer writes to a temporary file
// in the destination folder and renames it on finish(); a writer destroyed
// before finish() removes its temporary file, so a failure never leaves a
// partial or corrupt output.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "util/result.h"

namespace noisegen::io {

enum class ImageFormat { exr, png, npy };

// By extension: .exr, .png, .npy (case-insensitive).
std::optional<ImageFormat> formatFromPath(const std::filesystem::path& path);

// "{fieldName} 'x.txt': unknown extension (allowed: .exr, .png, .npy)" when
// formatFromPath() does not know the path's extension.
Status checkImageExtension(const std::string& path, std::string_view fieldName);

struct ImageDesc {
  int width = 0;
  int height = 0;
  // Names of the interleaved float channels, e.g. {"Y"} or {"R", "G", "B"}.
  std::vector<std::string> channels{"Y"};
};

class ImageWriter {
 public:
  virtual ~ImageWriter() = default;
  // `rows` full rows starting at row `y`, channels interleaved, row-major.
  // Bands must arrive in order, top to bottom, covering every row once.
  virtual Status writeRows(int y, int rows, const float* pixels) = 0;
  // Completes the file and renames it into place.
  virtual Status finish() = 0;
};

// EXR: float32 scanlines, channels by name, no compression (ZIP cost 40x the
//      time of the render on lavapipe; see docs/architecture.md).
// PNG: 8-bit, value v in [-1, 1] mapped to round((v + 1) * 127.5), clamped;
//      1 channel -> gray, 3 -> RGB, 4 -> RGBA.
// NPY: float32 little-endian, shape (height, width) for one channel, else
//      (height, width, channels).
Result<std::unique_ptr<ImageWriter>> openImageWriter(const std::filesystem::path& path,
                                                     const ImageDesc& desc);

}  // namespace noisegen::io
