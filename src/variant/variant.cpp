#include "variant/variant.h"

#include <charconv>
#include <span>
#include <string>
#include <vector>

#include "util/error_text.h"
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

// A canonical name that stops early says in words which fields it lacks.
std::string missingFields(const std::vector<std::string_view>& parts) {
  static constexpr std::string_view kFields[] = {"dimension", "gradient", "hash", "fade", "split"};
  std::string missing;
  for (std::size_t i = parts.size(); i < std::size(kFields); ++i) {
    missing += (missing.empty() ? "" : ", ") + std::string(kFields[i]);
  }
  return missing.empty() ? "" : " (missing: " + missing + ")";
}

// Why the variant's split does not apply to the rest of it, naming the split
// field; "" when it does.
std::string splitRefusal(const Variant& variant) {
  const SplitInfo& split = info(variant.split);
  const HashInfo& hash = info(variant.hash);
  const std::string name = field("split") + " " + std::string(split.name) + ": ";
  if (variant.dim < split.minDim || variant.dim > split.maxDim) {
    return name + "applies to dim " + std::to_string(split.minDim) + " to " +
           std::to_string(split.maxDim) + " (got " + std::to_string(variant.dim) + ")";
  }
  if (meets(hash, split.need)) return "";
  const std::string allowed = " (" + hashesThatMeet(split.need) + ")";
  const std::string bad = "'" + std::string(hash.name) + "'";
  switch (split.need) {
    case SplitNeed::permutation:
      return name + "reads the permutation tables from textures, so it needs a hash that has them" +
             allowed + "; " + bad + " has none";
    case SplitNeed::period:
      return name + "wraps its texture over the hash period, so it needs a periodic hash" +
             allowed + "; " + bad + " has none";
    case SplitNeed::nesting:
      return name + "needs a nested hash" + allowed + "; " + bad + " is not nested";
    case SplitNeed::nothing:
      break;
  }
  return "";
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
  const std::string shown = field("spec") + " " + quoteToken(name);
  const auto parts = splitOn(name, '-');
  if (parts.size() < 5) {
    return usageError(shown +
                      ": expected d<dim>-<gradient>-<hash>-<fade>-<split>[-s<seed>][shaping], "
                      "e.g. d3-corner-mod61-quintic-compute" +
                      missingFields(parts));
  }
  Variant variant;
  if (parts[0].size() < 2 || parts[0][0] != 'd' ||
      !parseCanonicalWhole(parts[0].substr(1), variant.dim) || variant.dim < kMinDim ||
      variant.dim > kMaxDim) {
    return usageError(shown + ": dimension must be d1 to d4");
  }
  // The axis words in order; each error names the word and what is allowed.
  // The axis words in order; each error names the word and what is allowed.
  const auto axis = [&](auto rows, std::string_view word, std::string_view what) {
    auto row = findNamed(rows, word, "spec", what);
    if (!row) {
      row = usageError(shown + ": unknown " + std::string(what) + " " + quoteToken(word) +
                       " (allowed: " + joinedNames(rows) + ")");
    }
    return row;
  };
  const auto gradient = axis(gradients(), parts[1], "gradient");
  if (!gradient) return gradient.error();
  const auto hash = axis(hashes(), parts[2], "hash");
  if (!hash) return hash.error();
  const auto fade = axis(fades(), parts[3], "fade");
  if (!fade) return fade.error();
  const auto split = axis(splits(), parts[4], "split");
  if (!split) return split.error();
  variant.gradient = (*gradient)->value;
  variant.hash = (*hash)->value;
  variant.fade = (*fade)->value;
  variant.split = (*split)->value;
  std::size_t next = 5;
  if (parts.size() > next && !parts[next].empty() && parts[next][0] == 's') {
    const auto seedText = parts[next++];
    if (seedText.size() < 2 || !parseCanonicalWhole(seedText.substr(1), variant.seed) ||
        variant.seed == 0) {
      return usageError(shown + ": seed suffix must be s1 to s4294967295 (seed 0 has no suffix)");
    }
  }
  const std::span<const std::string_view> rest(parts.data() + next, parts.size() - next);
  if (const Status shaped = parseShapingSuffix(rest, variant.dim, variant.shaping); !shaped) {
    return usageError(shown + ": " + plainText(shaped.error()));
  }
  const Status status = validate(variant);
  // Inside a name, the fields are the name's parts: spelled plain.
  if (!status) return usageError(shown + ": " + plainText(status.error()));
  return variant;
}

Status validate(const Variant& variant) {
  if (variant.dim < kMinDim || variant.dim > kMaxDim) {
    return usageError(field("dim") + " " + std::to_string(variant.dim) +
                      ": dimension must be 1 to 4");
  }
  NG_TRY(validateShaping(variant));
  if (std::string refusal = splitRefusal(variant); !refusal.empty()) {
    return usageError(std::move(refusal));
  }
  return okStatus();
}

}  // namespace noisegen
