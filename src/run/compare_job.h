// `noisegen compare` as a library call: the figure rendered on the device
// and written to the request's image.
#pragma once

#include <string>

#include "request/compare_request.h"
#include "util/result.h"

namespace noisegen {

struct CompareReport {
  int width = 0;
  int height = 0;
  std::string panels;  // "original, improved, corner, modified"
};

Result<CompareReport> writeCompareFigure(const CompareRequest& request);

}  // namespace noisegen
