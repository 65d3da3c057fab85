// A 5x7 bitmap font (upper-case letters, digits, space, - ( ) . : / = + ,), for
// the labels of the figures noisegen renders itself; no font library needed.
#pragma once

#include <span>
#include <string_view>

namespace noisegen::io {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;

// Pixels of the text's width at `scale` (glyphs plus one column of spacing).
int textWidth(std::string_view text, int scale);

// Writes `value` into the covered pixels of a one-channel row-major image.
// Lower-case letters are drawn upper-case; other characters as blanks.
// Pixels outside the image are skipped.
void drawText(std::span<float> image, int width, int height, int x, int y, std::string_view text,
              int scale, float value);

}  // namespace noisegen::io
