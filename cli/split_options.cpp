#include "cli/split_options.h"

namespace noisegen::cli {

void addSplitOptions(CLI::App& command, SplitCliOptions& options) {
  command
      .add_option("--texels-per-unit", options.texelsPerUnit,
                  "Splits texture/factorized: texels per lattice unit of the lookup texture, " +
                      std::to_string(kMinTexelsPerUnit) + " to " +
                      std::to_string(kMaxTexelsPerUnit))
      ->capture_default_str();
  command
      .add_option(
          "--texture-format", options.format,
          "Lookup texture format: float32 (R32F/RG32F/RGBA32F) or float16 (R16F/RG16F/RGBA16F)")
      ->capture_default_str();
  command
      .add_option("--table-layout", options.tableLayout,
                  "Split table: gems (GPU Gems 2 ch. 26: 2D permutation texture + combined "
                  "permutation-gradient table) or plain (permutation + gradient tables)")
      ->capture_default_str();
}

Result<SplitOptions> resolveSplitOptions(const SplitCliOptions& options) {
  SplitOptions out;
  if (options.texelsPerUnit < kMinTexelsPerUnit || options.texelsPerUnit > kMaxTexelsPerUnit) {
    return usageError("--texels-per-unit " + std::to_string(options.texelsPerUnit) + ": must be " +
                      std::to_string(kMinTexelsPerUnit) + " to " +
                      std::to_string(kMaxTexelsPerUnit));
  }
  out.texelsPerUnit = options.texelsPerUnit;
  const auto format = findTextureFormat(options.format);
  if (!format) {
    return usageError("--texture-format '" + options.format +
                      "': unknown format (allowed: float32, float16)");
  }
  out.format = *format;
  const auto layout = findTableLayout(options.tableLayout);
  if (!layout) {
    return usageError("--table-layout '" + options.tableLayout +
                      "': unknown layout (allowed: gems, plain)");
  }
  out.tableLayout = *layout;
  return out;
}

}  // namespace noisegen::cli
