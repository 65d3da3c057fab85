// Streaming image writers: rows arrive in bands, in order, so a render of any
// size needs only one band in memory. Every writer writes to a temporary file
// in the destination folder and renames it on finish(); a writer destroyed
// before finish() removes its temporary file, so a failure never leaves a
// partial or corrupt output.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "util/result.h"

namespace noisegen::io {

enum class ImageFormat { exr, png, npy, ktx2 };

// By extension: .exr, .png, .npy, .ktx2 (case-insensitive).
std::optional<ImageFormat> formatFromPath(const std::filesystem::path& path);

// "{fieldName} 'x.txt': unknown extension (allowed: .exr, .png, .npy, .ktx2)"
// when formatFromPath() does not know the path's extension.
Status checkImageExtension(const std::string& path, std::string_view fieldName);

// OpenEXR's compressions, by the names OpenEXR gives them.
enum class ExrCompression { none, rle, zips, zip, piz, pxr24, b44, dwaa, dwab };

struct ExrCompressionInfo {
  ExrCompression value;
  std::string_view name;
  std::string_view description;
  bool lossy;
};
std::span<const ExrCompressionInfo> exrCompressions();

// How the float samples are stored. The defaults are the files noisegen
// always wrote: float32 EXR and NPY, 8-bit PNG mapping [-1, 1] to 0..255.
struct Encoding {
  ExrCompression compression = ExrCompression::none;
  // EXR: HALF channels; KTX2: R16_SFLOAT (and RG16, RGBA16).
  bool half = false;
  // Integer codes: PNG 8 or 16 bits (0 means 8); KTX2 8 or 16 (UNORM), 0
  // for float.
  int bitDepth = 0;
  // Integer codes map [rangeMin, rangeMax] to 0..2^bits - 1, clamped.
  double rangeMin = -1.0;
  double rangeMax = 1.0;
  // Colour: the mapped value is linear and is written with the sRGB transfer
  // function (PNG's sRGB chunk, KTX2's *_SRGB formats); EXR stays linear.
  bool srgb = false;
};

struct ImageDesc {
  int width = 0;
  int height = 0;
  // Names of the interleaved float channels, e.g. {"Y"} or {"R", "G", "B"}.
  std::vector<std::string> channels{"Y"};
  // Slices of a volume, each width x height; their rows arrive one slice
  // after the other (row y of slice z is row z * height + y).
  int depth = 1;
  Encoding encoding;
  // Text the file records about itself (EXR string attributes, PNG tEXt
  // chunks, KTX2 key/value data; NPY has no place for it), e.g.
  // {"noisegen.variant", "d3-corner-mod61-quintic-compute"}.
  std::vector<std::pair<std::string, std::string>> attributes;

  // Rows the writer receives: height * depth.
  int totalRows() const { return height * depth; }
};

class ImageWriter {
 public:
  virtual ~ImageWriter() = default;
  // `rows` full rows starting at row `y` (of totalRows()), channels
  // interleaved, row-major. Bands must arrive in order, top to bottom,
  // covering every row once.
  virtual Status writeRows(int y, int rows, const float* pixels) = 0;
  // Completes the file and renames it into place.
  virtual Status finish() = 0;
};

// EXR:  float32 (or half) scanlines, channels by name, the chosen compression
//       (none by default: ZIP cost 40x the time of the render on lavapipe;
//       docs/architecture.md); a volume is one tall image, slice z in rows
//       [z * height, (z + 1) * height).
// PNG:  8- or 16-bit, value v in [rangeMin, rangeMax] mapped to 0..max,
//       clamped (round((v + 1) * 127.5) by default); 1 channel -> gray, 3 ->
//       RGB, 4 -> RGBA; a volume is one tall image as for EXR.
// NPY:  float32 little-endian, shape (height, width), (height, width,
//       channels), and for a volume (depth, height, width[, channels]).
// KTX2: one level of a 2D or 3D texture (io/ktx2_writer.h).
Result<std::unique_ptr<ImageWriter>> openImageWriter(const std::filesystem::path& path,
                                                     const ImageDesc& desc);

}  // namespace noisegen::io
