#include "spec/spec.h"

#include <charconv>
#include <span>
#include <string>
#include <vector>

#include "spec/registry.h"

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

std::string canonicalName(const Spec& spec) {
  std::string name = "d" + std::to_string(spec.dim);
  name += '-';
  name += info(spec.gradient).name;
  name += '-';
  name += info(spec.hash).name;
  name += '-';
  name += info(spec.fade).name;
  name += '-';
  name += info(spec.split).name;
  if (spec.seed != 0) name += "-s" + std::to_string(spec.seed);
  name += shapingSuffix(spec.shaping, spec.dim);
  return name;
}

Result<Spec> parseSpec(std::string_view name) {
  const std::string shown(name);
  const auto parts = splitOn(name, '-');
  if (parts.size() < 5) {
    return usageError("--spec '" + shown +
                      "': expected d<dim>-<gradient>-<hash>-<fade>-<split>[-s<seed>][shaping], "
                      "e.g. d3-corner-mod61-quintic-compute");
  }
  Spec spec;
  if (parts[0].size() < 2 || parts[0][0] != 'd' ||
      !parseCanonicalUnsigned(parts[0].substr(1), spec.dim) || spec.dim < kMinDim ||
      spec.dim > kMaxDim) {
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
  spec.gradient = *gradient;
  spec.hash = *hash;
  spec.fade = *fade;
  spec.split = *split;
  std::size_t next = 5;
  if (parts.size() > next && !parts[next].empty() && parts[next][0] == 's') {
    const auto seedText = parts[next++];
    if (seedText.size() < 2 ||
        !parseCanonicalUnsigned(seedText.substr(1), spec.seed) || spec.seed == 0) {
      return usageError("--spec '" + shown +
                        "': seed suffix must be s1 to s4294967295 (seed 0 has no suffix)");
    }
  }
  const std::span<const std::string_view> rest(parts.data() + next, parts.size() - next);
  if (const Status shaped = parseShapingSuffix(rest, spec.dim, spec.shaping); !shaped) {
    return usageError("--spec '" + shown + "': " + shaped.error().message);
  }
  const Status status = validate(spec);
  if (!status) return usageError("--spec '" + shown + "': " + status.error().message);
  return spec;
}

Status validate(const Spec& spec) {
  if (spec.dim < kMinDim || spec.dim > kMaxDim) {
    return usageError("--dim " + std::to_string(spec.dim) + ": dimension must be 1 to 4");
  }
  NG_TRY(validateShaping(spec));
  switch (spec.split) {
    case Split::compute:
      return okStatus();
    case Split::table:
      if (spec.hash != Hash::perm) {
        return usageError("split 'table' reads permutation tables and needs hash 'perm'");
      }
      return okStatus();
    case Split::texture:
      if (spec.dim > 2) {
        return usageError("split 'texture' bakes 1D/2D noise and needs dim 1 or 2");
      }
      if (info(spec.hash).period == 0) {
        return usageError("split 'texture' wraps its texture over the hash period; '" +
                          std::string(info(spec.hash).name) + "' has none (use mod61, mod289 or perm)");
      }
      return okStatus();
    case Split::factorized:
      if (spec.dim < 3) {
        return usageError("split 'factorized' applies to dim 3 and 4");
      }
      if (!info(spec.hash).nested) {
        return usageError("split 'factorized' needs a nested hash (mod61 or mod289); '" +
                          std::string(info(spec.hash).name) + "' is not nested");
      }
      return okStatus();
  }
  return usageError("unknown split");
}

}  // namespace noisegen
