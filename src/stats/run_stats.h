// `noisegen stats` from request to files: collect the statistics, then write
// the JSON, CSV and disassembly as one transaction (all of them or none).
#pragma once

#include "request/stats_request.h"
#include "stats/collect.h"
#include "util/result.h"

namespace noisegen::stats {

Result<StatsReport> runStats(const StatsJob& job);

}  // namespace noisegen::stats
