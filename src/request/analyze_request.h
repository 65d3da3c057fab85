// `noisegen analyze` as a request, read once from its fields: a variant's
// measured quality (the default), every hash's own measures (--hashes), or
// one hash's output stream for a test battery (--hash-stream).
#pragma once

#include <string>

#include "analyze/analysis.h"
#include "request/fields.h"
#include "util/result.h"

namespace noisegen {

enum class AnalyzeMode { variant, hashes, hashStream };

struct AnalyzeRunRequest {
  AnalyzeMode mode = AnalyzeMode::variant;
  analyze::AnalyzeRequest analysis;  // the variant mode's request
  std::string json;                  // "" none, "-" stdout instead of the table
  std::string png;                   // the report image, or ""
  std::string device;
  // --hashes and --hash-stream read the dimension and the seed only.
  int dim = 3;
  std::uint32_t seed = 0;
  Hash hash = Hash::pcg;   // --hash-stream
  std::int64_t words = 0;  // 0 with output "-": until the reader stops
  std::string output;      // --hash-stream's file, or "-"
};

// Fields that do nothing in the chosen mode are refused with the reason.
Result<AnalyzeRunRequest> analyzeRequestFromFields(const Fields& fields);

}  // namespace noisegen
