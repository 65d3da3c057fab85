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

// The variants of the spec and matrix fields (bench, stats); neither given:
// bench::defaultMatrix().
Result<std::vector<Variant>> matrixVariantsFromFields(const Fields& fields);

// The custom function of the custom, entry and dim fields, read and checked
// before any device opens; empty without custom (when entry and dim are
// refused).
Result<std::optional<bench::CustomFunction>> customFromFields(const Fields& fields);

}  // namespace noisegen
