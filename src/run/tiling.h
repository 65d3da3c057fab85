// Exact tiling (docs/cli.md "Tiling"): with a period, a render tiles when
// the image spans a whole number of periods on every axis it spans (x by
// its width, y by its height, z by a volume's depth), since the noise
// repeats exactly every period there. Anything else is refused with the
// numbers, rather than written under a name that promises a tile.
#pragma once

#include "util/result.h"
#include "variant/variant.h"

namespace noisegen {

// Axes an image of `depth` slices spans for `variant`: x, then y (dim >= 2),
// then z (a volume).
int spannedAxes(const Variant& variant, int depth);

// The scale at which a width x height (x depth) image is exactly one period
// on every spanned axis: period_x / width, when the other axes agree.
// Errors name {tile}, {period} and {size}.
Result<double> tileScale(const Variant& variant, int width, int height, int depth);

// Refuses an image that does not span whole periods on a spanned axis;
// nothing to check without a period. Errors name {period}, {size}, {scale}.
Status checkTiles(const Variant& variant, int width, int height, int depth, double scale);

}  // namespace noisegen
