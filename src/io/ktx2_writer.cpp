// KTX 2.0 (Khronos' container for Vulkan textures), written to the
// specification (https://registry.khronos.org/KTX/specs/2.0/ktxspec.v2.html):
// identifier, header, index, one level, a basic data format descriptor
// (Khronos Data Format 1.3) and key/value data, then the texels, streamed
// slice by slice. One mip level, no supercompression. A volume is a 3D
// texture (pixelDepth = its slices), a plane a 2D texture (pixelDepth 0).
//
// The level's size is known before the first texel (uncompressed), so the
// header is final when it is written and the texels follow in the order
// they are rendered: z slices, rows, texels, the order the specification
// prescribes for a level.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include <Imath/half.h>
#include <vulkan/vulkan_core.h>

#include "io/atomic_file.h"
#include "io/band_writer.h"
#include "io/codes.h"
#include "io/ktx2_format.h"

namespace noisegen::io {
namespace {

// «KTX 20»\r\n\x1A\n
constexpr unsigned char kIdentifier[12] = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32,
                                           0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};
constexpr std::size_t kHeaderBytes = 80;      // identifier, header, index
constexpr std::size_t kLevelIndexBytes = 24;  // one level

// Khronos Data Format: colour model RGBSDA, BT.709 primaries, transfer
// linear or sRGB, sample qualifiers and the alpha channel's id.
constexpr std::uint32_t kModelRgbsda = 1;
constexpr std::uint32_t kPrimariesBt709 = 1;
constexpr std::uint32_t kTransferLinear = 1;
constexpr std::uint32_t kTransferSrgb = 2;
constexpr std::uint32_t kVersion13 = 2;
constexpr std::uint32_t kQualifierLinear = 0x10;
constexpr std::uint32_t kQualifierSigned = 0x40;
constexpr std::uint32_t kQualifierFloat = 0x80;
constexpr std::uint32_t kChannelAlpha = 15;

void put32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}
void put64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}
void padTo(std::string& out, std::size_t alignment) {
  while (out.size() % alignment != 0) out += '\0';
}

std::string dataFormatDescriptor(const Ktx2Format& format) {
  const auto samples = static_cast<std::uint32_t>(format.components);
  const std::uint32_t blockBytes = 24 + 16 * samples;
  std::string out;
  put32(out, 4 + blockBytes);  // dfdTotalSize
  put32(out, 0);               // vendorId KHRONOS, descriptorType BASICFORMAT
  put32(out, kVersion13 | (blockBytes << 16));
  put32(out, kModelRgbsda | (kPrimariesBt709 << 8) |
                 ((format.srgb ? kTransferSrgb : kTransferLinear) << 16));  // flags 0: straight
  put32(out, 0);  // texel block 1x1x1x1 (each dimension - 1)
  put32(out, static_cast<std::uint32_t>(format.texelBytes()));  // bytesPlane0
  put32(out, 0);                                                // bytesPlane4..7
  const std::uint32_t bits = static_cast<std::uint32_t>(format.componentBytes) * 8;
  for (std::uint32_t i = 0; i < samples; ++i) {
    const bool alpha = samples == 4 && i == 3;
    std::uint32_t channel = alpha ? kChannelAlpha : i;
    if (format.isFloat) channel |= kQualifierFloat | kQualifierSigned;
    // An sRGB format's alpha is linear.
    if (format.srgb && alpha) channel |= kQualifierLinear;
    put32(out, (i * bits) | ((bits - 1) << 16) | (channel << 24));
    put32(out, 0);  // sample position 0, 0, 0, 0
    if (format.isFloat) {
      // The float formats' nominal range, -1.0 to 1.0, in the sample's own bits.
      put32(out, bits == 32 ? 0xBF800000u : 0xBC00u);
      put32(out, bits == 32 ? 0x3F800000u : 0x3C00u);
    } else {
      put32(out, 0);
      put32(out, bits == 16 ? 0xFFFFu : 0xFFu);
    }
  }
  return out;
}

// Sorted by key, as the specification requires; each value NUL-terminated.
std::string keyValueData(const ImageDesc& desc) {
  std::vector<std::pair<std::string, std::string>> entries = desc.attributes;
  entries.emplace_back("KTXorientation", desc.depth > 1 ? "rdi" : "rd");
  entries.emplace_back("KTXwriter", "noisegen " NOISEGEN_VERSION);
  std::sort(entries.begin(), entries.end());
  std::string out;
  for (const auto& [key, value] : entries) {
    const std::string pair = key + '\0' + value + '\0';
    put32(out, static_cast<std::uint32_t>(pair.size()));
    out += pair;
    padTo(out, 4);
  }
  return out;
}

std::string fileStart(const ImageDesc& desc, const Ktx2Format& format) {
  const std::string dfd = dataFormatDescriptor(format);
  const std::string kvd = keyValueData(desc);
  const std::size_t dfdOffset = kHeaderBytes + kLevelIndexBytes;
  const std::size_t kvdOffset = dfdOffset + dfd.size();
  const std::size_t alignment = std::lcm(static_cast<std::size_t>(format.texelBytes()), 4);
  const std::size_t end = kvdOffset + kvd.size();
  const std::size_t levelOffset = (end + alignment - 1) / alignment * alignment;
  const std::uint64_t levelBytes = std::uint64_t(desc.width) * std::uint64_t(desc.height) *
                                   std::uint64_t(desc.depth) * std::uint64_t(format.texelBytes());
  std::string out(reinterpret_cast<const char*>(kIdentifier), sizeof kIdentifier);
  put32(out, format.vkFormat);
  put32(out, static_cast<std::uint32_t>(format.componentBytes));  // typeSize
  put32(out, static_cast<std::uint32_t>(desc.width));
  put32(out, static_cast<std::uint32_t>(desc.height));
  put32(out, desc.depth > 1 ? static_cast<std::uint32_t>(desc.depth) : 0);
  put32(out, 0);  // layerCount: not an array
  put32(out, 1);  // faceCount
  put32(out, 1);  // levelCount
  put32(out, 0);  // supercompressionScheme: none
  put32(out, static_cast<std::uint32_t>(dfdOffset));
  put32(out, static_cast<std::uint32_t>(dfd.size()));
  put32(out, static_cast<std::uint32_t>(kvdOffset));
  put32(out, static_cast<std::uint32_t>(kvd.size()));
  put64(out, 0);  // sgdByteOffset
  put64(out, 0);  // sgdByteLength
  put64(out, levelOffset);
  put64(out, levelBytes);
  put64(out, levelBytes);  // uncompressedByteLength
  out += dfd;
  out += kvd;
  out.append(levelOffset - out.size(), '\0');
  return out;
}

class Ktx2Writer final : public BandWriter {
 public:
  Ktx2Writer(const std::filesystem::path& path, const ImageDesc& desc, const Ktx2Format& format,
             std::unique_ptr<AtomicFile> file)
      : BandWriter(path, desc), format_(format), file_(std::move(file)) {}

 private:
  Status encodeRows(int, int rows, const float* pixels) override {
    const std::size_t channels = desc().channels.size();
    const std::size_t texels = static_cast<std::size_t>(rows) * std::size_t(desc().width);
    bytes_.resize(texels * static_cast<std::size_t>(format_.texelBytes()));
    char* out = bytes_.data();
    const Encoding& encoding = desc().encoding;
    const int bits = format_.componentBytes * 8;
    for (std::size_t t = 0; t < texels; ++t) {
      for (int c = 0; c < format_.components; ++c) {
        // A fourth component added to three channels is alpha 1.
        const bool padded = static_cast<std::size_t>(c) >= channels;
        const float v = padded ? 1.0f : pixels[t * channels + static_cast<std::size_t>(c)];
        if (format_.isFloat && bits == 32) {
          std::memcpy(out, &v, 4);
        } else if (format_.isFloat) {
          const std::uint16_t h = Imath::half(v).bits();
          std::memcpy(out, &h, 2);
        } else {
          Encoding code = encoding;
          if (padded) code = Encoding{ExrCompression::none, false, bits, 0.0, 1.0, false};
          // The alpha of an sRGB texel is linear.
          if (c == 3) code.srgb = false;
          const std::uint32_t value = integerCode(v, code, bits);
          if (bits == 16) {
            const auto word = static_cast<std::uint16_t>(value);
            std::memcpy(out, &word, 2);
          } else {
            *out = static_cast<char>(value);
          }
        }
        out += format_.componentBytes;
      }
    }
    return file_->write({bytes_.data(), bytes_.size()});
  }

  Status complete() override { return file_->commit(); }
  void abandon() override { file_.reset(); }

  Ktx2Format format_;
  std::unique_ptr<AtomicFile> file_;
  std::vector<char> bytes_;
};

}  // namespace

Result<Ktx2Format> ktx2FormatFor(const ImageDesc& desc) {
  const auto channels = static_cast<int>(desc.channels.size());
  const int components = channels == 3 ? 4 : channels;
  const Encoding& e = desc.encoding;
  const auto pick = [&](std::uint32_t one, std::string_view n1, std::uint32_t two,
                        std::string_view n2, std::uint32_t four, std::string_view n4, int bytes,
                        bool isFloat, bool srgb) {
    if (components == 1) return Ktx2Format{one, n1, 1, bytes, isFloat, srgb};
    if (components == 2) return Ktx2Format{two, n2, 2, bytes, isFloat, srgb};
    return Ktx2Format{four, n4, 4, bytes, isFloat, srgb};
  };
  if (channels < 1 || channels > 4) {
    return usageError("a KTX2 texel holds 1 to 4 channels, not " + std::to_string(channels));
  }
  if (e.srgb && (e.bitDepth != 8 || components != 4)) {
    return usageError("KTX2 has sRGB formats for 8-bit colour only");
  }
  if (e.bitDepth == 8) {
    if (e.srgb)
      return Ktx2Format{VK_FORMAT_R8G8B8A8_SRGB, "VK_FORMAT_R8G8B8A8_SRGB", 4, 1, false, true};
    return pick(VK_FORMAT_R8_UNORM, "VK_FORMAT_R8_UNORM", VK_FORMAT_R8G8_UNORM,
                "VK_FORMAT_R8G8_UNORM", VK_FORMAT_R8G8B8A8_UNORM, "VK_FORMAT_R8G8B8A8_UNORM", 1,
                false, false);
  }
  if (e.bitDepth == 16) {
    return pick(VK_FORMAT_R16_UNORM, "VK_FORMAT_R16_UNORM", VK_FORMAT_R16G16_UNORM,
                "VK_FORMAT_R16G16_UNORM", VK_FORMAT_R16G16B16A16_UNORM,
                "VK_FORMAT_R16G16B16A16_UNORM", 2, false, false);
  }
  if (e.half) {
    return pick(VK_FORMAT_R16_SFLOAT, "VK_FORMAT_R16_SFLOAT", VK_FORMAT_R16G16_SFLOAT,
                "VK_FORMAT_R16G16_SFLOAT", VK_FORMAT_R16G16B16A16_SFLOAT,
                "VK_FORMAT_R16G16B16A16_SFLOAT", 2, true, false);
  }
  return pick(VK_FORMAT_R32_SFLOAT, "VK_FORMAT_R32_SFLOAT", VK_FORMAT_R32G32_SFLOAT,
              "VK_FORMAT_R32G32_SFLOAT", VK_FORMAT_R32G32B32A32_SFLOAT,
              "VK_FORMAT_R32G32B32A32_SFLOAT", 4, true, false);
}

Result<std::unique_ptr<ImageWriter>> openKtx2Writer(const std::filesystem::path& path,
                                                    const ImageDesc& desc) {
  auto format = ktx2FormatFor(desc);
  if (!format) {
    return usageError("cannot write '" + path.string() + "': " + format.error().message);
  }
  auto file = AtomicFile::create(path);
  if (!file) return file.error();
  NG_TRY(file->write(fileStart(desc, *format)));
  return std::unique_ptr<ImageWriter>(std::make_unique<Ktx2Writer>(
      path, desc, *format, std::make_unique<AtomicFile>(std::move(*file))));
}

}  // namespace noisegen::io
