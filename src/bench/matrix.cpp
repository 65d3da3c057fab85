#include "bench/matrix.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "io/read_file.h"
#include "run/limits.h"
#include "util/error_text.h"
#include "variant/registry.h"

namespace noisegen::bench {

std::vector<Variant> familiesWithoutPreset() {
  std::vector<Variant> out;
  for (const FamilyInfo& family : families()) {
    const bool named = std::any_of(presets().begin(), presets().end(),
                                   [&](const Preset& p) { return p.family == family.value; });
    if (named) continue;
    Variant variant;
    variant.family = family.value;
    out.push_back(variant);
  }
  return out;
}

std::vector<Variant> defaultMatrix() {
  std::vector<Variant> out;
  const auto add = [&](Variant variant, int dim, Split split) {
    variant.dim = dim;
    variant.split = split;
    if (validate(variant)) out.push_back(variant);
  };
  for (const Preset& preset : presets()) {
    for (int dim = kMinDim; dim <= kMaxDim; ++dim) {
      for (const SplitInfo& split : splits()) add(variantFromPreset(preset, dim), dim, split.value);
    }
  }
  for (const Variant& base : familiesWithoutPreset()) {
    for (int dim = kMinDim; dim <= kMaxDim; ++dim) {
      for (const SplitInfo& split : splits()) add(base, dim, split.value);
    }
  }
  return out;
}

Result<std::vector<Variant>> parseMatrix(std::string_view json, std::string_view origin) {
  const std::string prefix(origin);
  const auto parsed = nlohmann::json::parse(json, nullptr, false);
  if (parsed.is_discarded()) return usageError(prefix + ": not valid JSON");
  if (!parsed.is_array()) {
    return usageError(prefix + ": expected a JSON array of canonical variant names");
  }
  if (parsed.empty()) return usageError(prefix + ": the matrix is empty");
  std::vector<Variant> out;
  for (std::size_t i = 0; i < parsed.size(); ++i) {
    const std::string where = prefix + ": entry " + std::to_string(i);
    if (!parsed[i].is_string()) return usageError(where + " is not a string");
    const std::string name = parsed[i].get<std::string>();
    auto variant = parseVariant(name);
    if (!variant) {
      // parseVariant's messages name the spec field; say where the name came from instead.
      std::string message = variant.error().message;
      const std::string specPrefix = field("spec") + " " + quoteToken(name) + ": ";
      if (message.rfind(specPrefix, 0) == 0) message.erase(0, specPrefix.size());
      return usageError(where + " '" + name + "': " + message);
    }
    const Status valid = validate(*variant);
    if (!valid) return usageError(where + ": " + valid.error().message);
    out.push_back(*variant);
  }
  return out;
}

Result<std::vector<Variant>> readMatrixFile(const std::filesystem::path& path) {
  const std::string origin = field("matrix") + " " + path.string();
  auto text = io::readBoundedFile(path, kMaxMatrixBytes, "matrix");
  if (!text) return text.error();
  return parseMatrix(*text, origin);
}

}  // namespace noisegen::bench
