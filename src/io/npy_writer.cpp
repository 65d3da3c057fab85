// NPY format version 1.0 (numpy.lib.format): magic, a Python dict literal
// padded so the data starts 64-byte aligned, then raw little-endian float32.
// A volume's slices arrive in order, so (depth, height, width) is the same
// bytes as its rows one after the other.
#include <bit>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/atomic_file.h"
#include "io/band_writer.h"

namespace noisegen::io {
namespace {

std::string npyHeader(const ImageDesc& desc) {
  std::string shape = std::to_string(desc.height) + ", " + std::to_string(desc.width);
  if (desc.depth > 1) shape = std::to_string(desc.depth) + ", " + shape;
  if (desc.channels.size() > 1) shape += ", " + std::to_string(desc.channels.size());
  std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + shape + "), }";

  constexpr std::size_t kPrefix = 10;  // magic (6), version (2), header length (2)
  constexpr std::size_t kAlign = 64;
  const std::size_t unpadded = kPrefix + dict.size() + 1;  // + the closing '\n'
  dict.append((kAlign - unpadded % kAlign) % kAlign, ' ');
  dict += '\n';

  const auto length = static_cast<std::uint16_t>(dict.size());
  std::string header("\x93NUMPY\x01\x00", 8);
  header += static_cast<char>(length & 0xff);
  header += static_cast<char>(length >> 8);
  return header + dict;
}

class NpyWriter final : public BandWriter {
 public:
  NpyWriter(const std::filesystem::path& path, const ImageDesc& desc,
            std::unique_ptr<AtomicFile> file)
      : BandWriter(path, desc), file_(std::move(file)) {}

 private:
  Status encodeRows(int, int rows, const float* pixels) override {
    const std::size_t count = static_cast<std::size_t>(rows) *
                              static_cast<std::size_t>(desc().width) * desc().channels.size();
    if constexpr (std::endian::native == std::endian::little) {
      return file_->write({reinterpret_cast<const char*>(pixels), count * sizeof(float)});
    } else {
      std::vector<char> swapped(count * sizeof(float));
      for (std::size_t i = 0; i < count; ++i) {
        char bytes[sizeof(float)];
        std::memcpy(bytes, pixels + i, sizeof(float));
        for (std::size_t b = 0; b < sizeof(float); ++b) {
          swapped[i * sizeof(float) + b] = bytes[sizeof(float) - 1 - b];
        }
      }
      return file_->write({swapped.data(), swapped.size()});
    }
  }

  Status complete() override { return file_->commit(); }

  void abandon() override { file_.reset(); }

  std::unique_ptr<AtomicFile> file_;
};

}  // namespace

Result<std::unique_ptr<ImageWriter>> openNpyWriter(const std::filesystem::path& path,
                                                   const ImageDesc& desc) {
  auto file = AtomicFile::create(path);
  if (!file) return file.error();
  NG_TRY(file->write(npyHeader(desc)));
  return std::unique_ptr<ImageWriter>(
      std::make_unique<NpyWriter>(path, desc, std::make_unique<AtomicFile>(std::move(*file))));
}

}  // namespace noisegen::io
