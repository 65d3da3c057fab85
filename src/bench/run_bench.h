// `noisegen bench` as a library call: every row of the request timed on its
// device (and the CPU peers on 1 and all hardware threads), the report
// written as JSON and CSV where the request asks, and returned.
#pragma once

#include <functional>
#include <string>

#include "bench/report.h"
#include "request/bench_request.h"
#include "util/result.h"

namespace noisegen::bench {

// Called before each row with the rows done, the total and the row's name.
using RowProgress = std::function<void(int done, int total, const std::string& row)>;

Result<Report> runBench(const BenchRequest& request, const RowProgress& progress = {});

}  // namespace noisegen::bench
