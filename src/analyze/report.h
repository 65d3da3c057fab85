// An analysis as JSON (every number, the radial spectrum and the histogram
// included) and as a short aligned table for the terminal.
#pragma once

#include <string>

#include "analyze/analysis.h"

namespace noisegen::analyze {

std::string analysisJson(const Analysis& analysis);
std::string analysisTable(const Analysis& analysis);

}  // namespace noisegen::analyze
