// The Vulkan format a KTX2 file of an image gets (io/ktx2_writer.cpp):
// float32 samples as R32_SFLOAT (RG32, RGBA32), with Encoding::half as
// R16_SFLOAT, with Encoding::bitDepth 8 or 16 as R8_UNORM / R16_UNORM
// (colour: R8G8B8A8_SRGB). Three channels (a colour) get a fourth, alpha 1:
// three-component formats are rarely sampleable.
#pragma once

#include <cstdint>
#include <string_view>

#include "io/image_writer.h"

namespace noisegen::io {

struct Ktx2Format {
  std::uint32_t vkFormat;
  std::string_view name;  // "VK_FORMAT_R32_SFLOAT"
  int components;         // 1, 2 or 4
  int componentBytes;     // 1, 2 or 4
  bool isFloat;
  bool srgb;

  int texelBytes() const { return components * componentBytes; }
};

// The format of `desc` (1 to 4 channels; sRGB needs 8 bits).
Result<Ktx2Format> ktx2FormatFor(const ImageDesc& desc);

}  // namespace noisegen::io
