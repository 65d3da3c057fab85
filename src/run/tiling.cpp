#include "run/tiling.h"

#include <cmath>
#include <string>

#include "util/error_text.h"
#include "variant/shaping.h"

namespace noisegen {
namespace {

int side(int axis, int width, int height, int depth) {
  return axis == 0 ? width : axis == 1 ? height : depth;
}

const char* axisName(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

}  // namespace

int spannedAxes(const Variant& variant, int depth) {
  if (variant.dim < 2) return 1;
  return depth > 1 && variant.dim >= 3 ? 3 : 2;
}

Result<double> tileScale(const Variant& variant, int width, int height, int depth) {
  const Shaping& s = variant.shaping;
  if (!hasPeriod(s)) {
    return usageError(field("tile") + ": needs " + field("period") +
                      " (the tile is one period of the lattice)");
  }
  const double scale = double(s.period[0]) / double(width);
  for (int axis = 1; axis < spannedAxes(variant, depth); ++axis) {
    const int pixels = side(axis, width, height, depth);
    const double wanted = double(s.period[static_cast<std::size_t>(axis)]) / double(pixels);
    if (std::abs(wanted - scale) > 1e-12 * scale) {
      return usageError(field("tile") + ": one period is " + std::to_string(s.period[0]) +
                        " cells over " + std::to_string(width) + " pixels along x but " +
                        std::to_string(s.period[static_cast<std::size_t>(axis)]) + " over " +
                        std::to_string(pixels) + " along " + axisName(axis) + "; give a " +
                        field("size") + " in the proportions of the " + field("period"));
    }
  }
  return scale;
}

Status checkTiles(const Variant& variant, int width, int height, int depth, double scale) {
  const Shaping& s = variant.shaping;
  if (!hasPeriod(s)) return okStatus();
  for (int axis = 0; axis < spannedAxes(variant, depth); ++axis) {
    const int pixels = side(axis, width, height, depth);
    const int period = s.period[static_cast<std::size_t>(axis)];
    const double span = double(pixels) * scale;
    const double periods = span / double(period);
    const double whole = std::round(periods);
    if (whole >= 1.0 && std::abs(periods - whole) <= 1e-9 * whole) continue;
    return usageError(field("period") + " " + std::to_string(period) + ": the image spans " +
                      messageNumber(span) + " lattice units along " + axisName(axis) + " (" +
                      std::to_string(pixels) + " pixels x " + field("scale") + " " +
                      messageNumber(scale) +
                      "), not a whole number of periods, so it would not "
                      "tile; give " +
                      field("tile") + " (" + field("scale") + " " +
                      messageNumber(double(period) / double(pixels)) + ")");
  }
  return okStatus();
}

}  // namespace noisegen
