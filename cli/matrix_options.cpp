#include "cli/matrix_options.h"

#include <fstream>
#include <sstream>

#include "bench/matrix.h"

namespace noisegen::cli {

void addMatrixOptions(CLI::App& command, MatrixCliOptions& options, const std::string& verb) {
  command.add_option("--spec", options.variants,
                     "Canonical variant name to " + verb +
                         "; repeatable (default: every preset in dims 1-4 and every valid split)");
  command.add_option("--matrix", options.matrix,
                     "JSON file holding an array of canonical variant names to " + verb);
  command.add_option("--custom", options.custom,
                     "GLSL file defining float NAME(vecN p), to " + verb +
                         " in the same harness as row custom:NAME");
  options.entryOption =
      command.add_option("--entry", options.entry, "Function to " + verb + " in the --custom file");
  options.dimOption = command
                          .add_option("--dim", options.customDim,
                                      "Dimension N of the --custom function's vecN argument, "
                                      "1 to 4")
                          ->capture_default_str();
}

Result<std::vector<Variant>> resolveMatrix(const MatrixCliOptions& options) {
  std::vector<Variant> out;
  for (const std::string& name : options.variants) {
    auto variant = parseVariant(name);
    if (!variant) return variant.error();
    const Status valid = validate(*variant);
    if (!valid) return usageError("--spec '" + name + "': " + valid.error().message);
    out.push_back(*variant);
  }
  if (!options.matrix.empty()) {
    auto variants = bench::readMatrixFile(options.matrix);
    if (!variants) return variants.error();
    out.insert(out.end(), variants->begin(), variants->end());
  }
  if (out.empty()) out = bench::defaultMatrix();
  return out;
}

Result<std::optional<bench::CustomFunction>> resolveCustom(const MatrixCliOptions& options) {
  if (options.custom.empty()) {
    if (options.entryOption->count() > 0)
      return usageError("--entry: only meaningful with --custom");
    if (options.dimOption->count() > 0) return usageError("--dim: only meaningful with --custom");
    return std::optional<bench::CustomFunction>();
  }
  if (options.entry.empty()) {
    return usageError("--custom " + options.custom + ": --entry NAME names the function to use");
  }
  std::ifstream in(options.custom, std::ios::binary);
  if (!in) return usageError("--custom " + options.custom + ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  bench::CustomFunction function{text.str(), options.custom, options.entry, options.customDim};
  NG_TRY(bench::checkCustomFunction(function));  // before the device opens
  return std::optional<bench::CustomFunction>(std::move(function));
}

}  // namespace noisegen::cli
