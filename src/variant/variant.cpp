#include "variant/variant.h"

#include <charconv>
#include <span>
#include <string>
#include <vector>

#include "variant/registry.h"

namespace noisegen {
namespace {

std::vector<std::string_view> splitOn(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return parts;
}

// Digits only, no sign, no leading zeros (so the name parses back exactly).
template <typename Int>
bool parseCanonicalUnsigned(std::string_view text, Int& out) {
  if (text.empty() || (text.size() > 1 && text[0] == '0')) return false;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
  }
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

}  // namespace

std::string canonicalName(const Variant& variant) {
  std::string name = "d" + std::to_string(variant.dim);
  name += '-';
  name += info(variant.gradient).name;
  name += '-';
  name += info(variant.hash).name;
  name += '-';
  name += info(variant.fade).name;
  name += '-';
  name += info(variant.split).name;
  if (variant.seed != 0) name += "-s" + std::to_string(variant.seed);
  name += shapingSuffix(variant.shaping, variant.dim);
  return name;
}

Result<Variant> parseVariant(std::string_view name) {
  const std::string shown(name);
  const auto parts = splitOn(name, '-');
  if (parts.size() < 5) {
    return usageError("--spec '" + shown +
                      "': expected d<dim>-<gradient>-<hash>-<fade>-<split>[-s<seed>][shaping], "
                      "e.g. d3-corner-mod61-quintic-compute");
  }
  Variant variant;
  if (parts[0].size() < 2 || parts[0][0] != 'd' ||
      !parseCanonicalUnsigned(parts[0].substr(1), variant.dim) || variant.dim < kMinDim ||
      variant.dim > kMaxDim) {
    return usageError("--spec '" + shown + "': dimension must be d1 to d4");
  }
  const auto gradient = findGradient(parts[1]);
  if (!gradient) {
    return usageError("--spec '" + shown + "': unknown gradient '" + std::string(parts[1]) +
                      "' (allowed: " + joinedGradientNames() + ")");
  }
  const auto hash = findHash(parts[2]);
  if (!hash) {
    return usageError("--spec '" + shown + "': unknown hash '" + std::string(parts[2]) +
                      "' (allowed: " + joinedHashNames() + ")");
  }
  const auto fade = findFade(parts[3]);
  if (!fade) {
    return usageError("--spec '" + shown + "': unknown fade '" + std::string(parts[3]) +
                      "' (allowed: " + joinedFadeNames() + ")");
  }
  const auto split = findSplit(parts[4]);
  if (!split) {
    return usageError("--spec '" + shown + "': unknown split '" + std::string(parts[4]) +
                      "' (allowed: " + joinedSplitNames() + ")");
  }
  variant.gradient = *gradient;
  variant.hash = *hash;
  variant.fade = *fade;
  variant.split = *split;
  std::size_t next = 5;
  if (parts.size() > next && !parts[next].empty() && parts[next][0] == 's') {
    const auto seedText = parts[next++];
    if (seedText.size() < 2 || !parseCanonicalUnsigned(seedText.substr(1), variant.seed) ||
        variant.seed == 0) {
      return usageError("--spec '" + shown +
                        "': seed suffix must be s1 to s4294967295 (seed 0 has no suffix)");
    }
  }
  const std::span<const std::string_view> rest(parts.data() + next, parts.size() - next);
  if (const Status shaped = parseShapingSuffix(rest, variant.dim, variant.shaping); !shaped) {
    return usageError("--spec '" + shown + "': " + shaped.error().message);
  }
  const Status status = validate(variant);
  if (!status) return usageError("--spec '" + shown + "': " + status.error().message);
  return variant;
}

Status validate(const Variant& variant) {
  if (variant.dim < kMinDim || variant.dim > kMaxDim) {
    return usageError("--dim " + std::to_string(variant.dim) + ": dimension must be 1 to 4");
  }
  NG_TRY(validateShaping(variant));
  switch (variant.split) {
    case Split::compute:
      return okStatus();
    case Split::table:
      if (variant.hash != Hash::perm) {
        return usageError("split 'table' reads permutation tables and needs hash 'perm'");
      }
      return okStatus();
    case Split::texture:
      if (variant.dim > 2) {
        return usageError("split 'texture' bakes 1D/2D noise and needs dim 1 or 2");
      }
      if (info(variant.hash).period == 0) {
        return usageError("split 'texture' wraps its texture over the hash period; '" +
                          std::string(info(variant.hash).name) +
                          "' has none (use mod61, mod289 or perm)");
      }
      return okStatus();
    case Split::factorized:
      if (variant.dim < 3) {
        return usageError("split 'factorized' applies to dim 3 and 4");
      }
      if (!info(variant.hash).nested) {
        return usageError("split 'factorized' needs a nested hash (mod61 or mod289); '" +
                          std::string(info(variant.hash).name) + "' is not nested");
      }
      return okStatus();
  }
  return usageError("unknown split");
}

}  // namespace noisegen
