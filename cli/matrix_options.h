// Which variants a command measures: --spec (repeatable), --matrix FILE, and
// a user's function through --custom FILE --entry NAME --dim N. Shared by
// bench (timings) and stats (compiler statistics).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/gpu_bench.h"
#include "util/result.h"
#include "variant/variant.h"

namespace noisegen::cli {

struct MatrixCliOptions {
  std::vector<std::string> variants;
  std::string matrix;
  std::string custom;
  std::string entry;
  int customDim = 3;
  CLI::Option* entryOption = nullptr;
  CLI::Option* dimOption = nullptr;
};

// `verb` says what the command does with a variant ("time", "measure").
void addMatrixOptions(CLI::App& command, MatrixCliOptions& options, const std::string& verb);

// --spec names, then the --matrix file's; neither: bench::defaultMatrix().
Result<std::vector<Variant>> resolveMatrix(const MatrixCliOptions& options);

// The --custom function, read and checked before any device opens; empty
// without --custom (when --entry and --dim are refused).
Result<std::optional<bench::CustomFunction>> resolveCustom(const MatrixCliOptions& options);

}  // namespace noisegen::cli
