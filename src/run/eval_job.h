// `noisegen eval` as a library call: the request's points read and
// evaluated on the CPU reference or on Vulkan. Nothing is returned for a
// batch with a bad line, so a caller never prints part of one.
#pragma once

#include <istream>
#include <vector>

#include "request/eval_request.h"
#include "util/result.h"

namespace noisegen {

struct EvalResult {
  std::vector<double> values;  // `channels` per point, in order
  int channels = 1;            // outputChannels(variant.shaping, variant.dim)
};

// Reads the points from request.input, or from `standardInput` for "-".
Result<EvalResult> evaluatePoints(const EvalRequest& request, std::istream& standardInput);

}  // namespace noisegen
