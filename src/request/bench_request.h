// `noisegen bench` as a request: what to time, on which grid, and where the
// results go, read once from the request's fields and checked (output
// folders included) before minutes of measuring.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bench/gpu_bench.h"
#include "request/fields.h"
#include "util/result.h"
#include "variant/variant.h"

namespace noisegen {

struct BenchRequest {
  std::vector<Variant> variants;  // default: bench::defaultMatrix()
  std::optional<bench::CustomFunction> custom;
  bool cpuPeers = false;
  bench::BenchOptions options;
  std::string json;  // "" for none
  std::string csv;
  std::string device;
};

Result<BenchRequest> benchRequestFromFields(const Fields& fields);

}  // namespace noisegen
