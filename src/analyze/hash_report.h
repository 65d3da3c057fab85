// The hash measures of every hash (analyze/hash_quality.h) as JSON and as an
// aligned table.
#pragma once

#include <span>
#include <string>

#include "analyze/hash_quality.h"

namespace noisegen::analyze {

std::string hashQualityJson(std::span<const HashQuality> hashes);
std::string hashQualityTable(std::span<const HashQuality> hashes);

}  // namespace noisegen::analyze
