// The one-picture report of an analysis, drawn by noisegen itself (the PNG
// writer and the bitmap font, no plotting library): the first slice, the log
// power spectrum, the radial spectrum and the histogram side by side, under
// the variant's name and its key numbers.
#pragma once

#include <vector>

#include "analyze/analysis.h"

namespace noisegen::analyze {

struct ReportImage {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;  // one channel, row-major, in [-1, 1] (black to white)
};

inline constexpr int kReportPanel = 384;

ReportImage reportImage(const Analysis& analysis);

}  // namespace noisegen::analyze
