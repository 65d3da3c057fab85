// `noisegen stats` as a request: the variants (and a custom function), the
// forms and GPU families to compile for, and where the results go, read once
// from the request's fields and checked before any pipeline compiles.
#pragma once

#include <string>

#include "request/fields.h"
#include "stats/collect.h"
#include "util/result.h"

namespace noisegen {

struct StatsJob {
  stats::StatsRequest stats;
  std::string json;    // "" for none
  std::string csv;     // "" for none
  std::string disasm;  // a folder, made when missing; "" for none
};

Result<StatsJob> statsRequestFromFields(const Fields& fields);

}  // namespace noisegen
