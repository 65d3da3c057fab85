// Float samples as integer codes (PNG, KTX2 UNORM): [rangeMin, rangeMax]
// maps linearly to 0..max, clamped, NaN to 0; a colour (Encoding::srgb) then
// goes through the sRGB transfer function (IEC 61966-2-1), so engines that
// read the file as sRGB get the linear value back.
#pragma once

#include <cmath>
#include <cstdint>

#include "io/image_writer.h"

namespace noisegen::io {

inline double srgbFromLinear(double t) {
  return t <= 0.0031308 ? 12.92 * t : 1.055 * std::pow(t, 1.0 / 2.4) - 0.055;
}

// The code of v with `bits` (8 or 16) bits. Written as
// (v - min) * (max / (rangeMax - rangeMin)), so the default range [-1, 1] at
// 8 bits is round((v + 1) * 127.5) exactly as noisegen always wrote it.
inline std::uint32_t integerCode(float v, const Encoding& encoding, int bits) {
  const double top = bits == 16 ? 65535.0 : 255.0;
  double scaled = (static_cast<double>(v) - encoding.rangeMin) *
                  (top / (encoding.rangeMax - encoding.rangeMin));
  if (!(scaled > 0.0)) return 0;  // also NaN
  if (scaled >= top) return static_cast<std::uint32_t>(top);
  if (encoding.srgb) scaled = top * srgbFromLinear(scaled / top);
  return static_cast<std::uint32_t>(scaled + 0.5);
}

}  // namespace noisegen::io
