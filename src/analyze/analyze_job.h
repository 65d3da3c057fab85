// `noisegen analyze` as a library call: the request's measurements made and
// its files written (the JSON, the PNG report, or a hash stream); returns
// what goes to standard output (the table, or the JSON for --json -).
#pragma once

#include <cstdio>
#include <string>

#include "request/analyze_request.h"
#include "util/result.h"

namespace noisegen::analyze {

// A hash stream to "-" goes to `standardOutput` until `words` are written
// or, with words 0, until the reader closes the pipe (not a failure).
Result<std::string> runAnalyzeJob(const AnalyzeRunRequest& request, std::FILE* standardOutput);

}  // namespace noisegen::analyze
