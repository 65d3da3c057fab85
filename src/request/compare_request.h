// `noisegen compare` as a request: which figure, its panels and the image to
// write.
#pragma once

#include <string>

#include "request/fields.h"
#include "run/comparison.h"
#include "util/result.h"

namespace noisegen {

struct CompareRequest {
  std::string output;          // .png, .exr or .npy
  ComparisonOptions figure;    // panel size, origin (x, y, z), scale
  bool shapingFigure = false;  // the shaping figure instead of the presets' comparison
  std::string device;
};

// The panels are 3D slices, so --origin takes at most x,y,z.
Result<CompareRequest> compareRequestFromFields(const Fields& fields);

}  // namespace noisegen
