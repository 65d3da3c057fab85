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

// The words a family's canonical name has after the dimension, in order.
std::vector<std::string_view> nameFields(const FamilyInfo& family) {
  std::vector<std::string_view> out;
  if (family.value != Family::gradient) out.push_back("family");
  if (!family.gradients.empty()) out.push_back("gradient");
  out.push_back("hash");
  if (family.fades) out.push_back("fade");
  if (family.value == Family::cellular) out.insert(out.end(), {"feature", "metric"});
  out.push_back("split");
  return out;
}

// A canonical name that stops early says in words which fields it lacks.
std::string missingFields(const std::vector<std::string_view>& fields, std::size_t given) {
  std::string missing;
  for (std::size_t i = given; i < fields.size(); ++i) {
    missing += (missing.empty() ? "" : ", ") + std::string(fields[i]);
  }
  return missing.empty() ? "" : " (missing: " + missing + ")";
}

std::string listOf(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

// Why the family does not take the variant's gradient set, fade or split,
// naming the field; "" when it takes them.
std::string familyRefusal(const Variant& variant) {
  const FamilyInfo& family = info(variant.family);
  const std::string which = field("family") + " " + std::string(family.name) + ": ";
  if (variant.dim < family.minDim || variant.dim > family.maxDim) {
    return which + "applies to dim " + std::to_string(family.minDim) + " to " +
           std::to_string(family.maxDim) + " (got " + std::to_string(variant.dim) + ")";
  }
  if (family.gradients.empty()) {
    if (variant.gradient != kUnusedGradient) {
      return field("gradient") + " " + std::string(info(variant.gradient).name) + ": " +
             std::string(family.name) + " noise has no gradients (its lattice points carry values)";
    }
  } else {
    const FamilyGradient* row = familyGradient(variant);
    const std::string name =
        field("gradient") + " " + std::string(info(variant.gradient).name) + ": ";
    if (row == nullptr) {
      std::vector<std::string_view> names;
      for (const FamilyGradient& g : family.gradients) names.push_back(info(g.gradient).name);
      return name + std::string(family.name) + " noise takes the gradients " + listOf(names);
    }
    if (variant.dim < row->minDim || variant.dim > row->maxDim) {
      return name + "with " + std::string(family.name) + " noise, applies to dim " +
             std::to_string(row->minDim) + " to " + std::to_string(row->maxDim) + " (got " +
             std::to_string(variant.dim) + ")" +
             (variant.gradient == Gradient::edge && variant.dim == 1
                  ? ": the cube edges' x components are 0 for a third of them"
                  : "");
    }
    if (row->onlyHash && *row->onlyHash != variant.hash) {
      return name + "is built on the 289 values of hash " + std::string(info(*row->onlyHash).name) +
             " (got " + std::string(info(variant.hash).name) + ")";
    }
  }
  if (variant.family == Family::cellular && !cellularTakes(info(variant.hash))) {
    std::vector<std::string_view> names;
    for (const HashInfo& h : hashes()) {
      if (cellularTakes(h)) names.push_back(h.name);
    }
    return field("hash") + " " + std::string(info(variant.hash).name) +
           ": cellular noise takes the hashes " + listOf(names) +
           " (a point and its value need several words per cell: pcg4d's four, or a "
           "small-range hash's chain)";
  }
  if (!family.fades && variant.fade != kUnusedFade) {
    return field("fade") + " " + std::string(info(variant.fade).name) + ": " +
           std::string(family.name) + " noise has no fade " + noFadeReason(family.value);
  }
  if (variant.family != Family::cellular && variant.cellular != Cellular{}) {
    return field("feature") + ", " + field("metric") + " and " + field("jitter") +
           ": apply to the cellular family only";
  }
  if (!kJitterRange.contains(variant.cellular.jitter)) {
    return field("jitter") + " " + messageNumber(variant.cellular.jitter) + ": must be " +
           kJitterRange.text();
  }
  for (const FamilySplit& split : family.splits) {
    if (split.split == variant.split) return "";
  }
  std::vector<std::string_view> names;
  for (const FamilySplit& split : family.splits) names.push_back(info(split.split).name);
  return field("split") + " " + std::string(info(variant.split).name) + ": " +
         std::string(family.name) + " noise takes split " + listOf(names) + " (" +
         std::string(family.splitReason) + ")";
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

std::string noFadeReason(Family family) {
  return family == Family::cellular
             ? "(it measures distances to feature points)"
             : "(each corner is weighted by the radial kernel (r^2 - d^2)^4)";
}

std::string canonicalName(const Variant& variant) {
  const FamilyInfo& family = info(variant.family);
  std::string name = "d" + std::to_string(variant.dim);
  if (variant.family != Family::gradient) name += "-" + std::string(family.name);
  if (!family.gradients.empty()) name += "-" + std::string(info(variant.gradient).name);
  name += "-" + std::string(info(variant.hash).name);
  if (family.fades) name += "-" + std::string(info(variant.fade).name);
  if (variant.family == Family::cellular) {
    name += "-" + std::string(info(variant.cellular.feature).name) + "-" +
            std::string(info(variant.cellular.metric).name);
  }
  name += "-" + std::string(info(variant.split).name);
  if (variant.family == Family::cellular && variant.cellular.jitter != 1.0) {
    name += "-j" + formatNumber(variant.cellular.jitter);
  }
  if (variant.seed != 0) name += "-s" + std::to_string(variant.seed);
  name += shapingSuffix(variant.shaping, variant.dim);
  return name;
}

Result<Variant> parseVariant(std::string_view name) {
  const std::string shown = field("spec") + " " + quoteToken(name);
  const auto parts = splitOn(name, '-');
  Variant variant;
  // The word after the dimension names the family, unless it is a gradient
  // set: the gradient family, whose names predate the families, has none.
  const FamilyInfo* family = &info(Family::gradient);
  if (parts.size() > 1) {
    for (const FamilyInfo& row : families()) {
      if (row.value != Family::gradient && row.name == parts[1]) family = &row;
    }
  }
  variant.family = family->value;
  const std::vector<std::string_view> fields = nameFields(*family);
  // parts[0] is the dimension; fields[k] is parts[k + 1].
  if (parts.size() < fields.size() + 1) {
    if (family->value == Family::gradient) {
      return usageError(shown +
                        ": expected d<dim>-<gradient>-<hash>-<fade>-<split>[-s<seed>][shaping], "
                        "e.g. d3-corner-mod61-quintic-compute, or a family after the dimension "
                        "(d3-value-mod61-quintic-compute, d3-simplex-edge-perm-compute, "
                        "d3-cellular-worley-pcg4d-f1-euclidean-compute)" +
                        missingFields(fields, parts.size() - 1));
    }
    std::string pattern = "d<dim>";
    for (std::string_view f : fields) {
      pattern += "-" + (f == "family" ? std::string(family->name) : "<" + std::string(f) + ">");
    }
    return usageError(shown + ": expected " + pattern + "[-s<seed>][shaping]" +
                      missingFields(fields, parts.size() - 1));
  }
  if (parts[0].size() < 2 || parts[0][0] != 'd' ||
      !parseCanonicalWhole(parts[0].substr(1), variant.dim) || variant.dim < kMinDim ||
      variant.dim > kMaxDim) {
    return usageError(shown + ": dimension must be d1 to d4");
  }
  // The axis words in order; each error names the word and what is allowed.
  const auto axis = [&](auto rows, std::string_view word, std::string_view what) {
    auto row = findNamed(rows, word, "spec", what);
    if (!row) {
      row = usageError(shown + ": unknown " + std::string(what) + " " + quoteToken(word) +
                       " (allowed: " + joinedNames(rows) + ")");
    }
    return row;
  };
  std::size_t next = 1;
  if (family->value != Family::gradient) ++next;
  if (!family->gradients.empty()) {
    if (family->value == Family::gradient && parts[next] == "gradient") {
      return usageError(shown +
                        ": the gradient family is written without its name "
                        "(d3-corner-mod61-quintic-compute)");
    }
    const auto gradient = axis(gradients(), parts[next++], "gradient");
    if (!gradient) {
      if (family->value != Family::gradient) return gradient.error();
      return usageError(gradient.error().message +
                        "; or a family after the dimension: value, simplex, cellular");
    }
    variant.gradient = (*gradient)->value;
  } else {
    variant.gradient = kUnusedGradient;
  }
  const auto hash = axis(hashes(), parts[next++], "hash");
  if (!hash) return hash.error();
  variant.hash = (*hash)->value;
  if (family->fades) {
    const auto fade = axis(fades(), parts[next++], "fade");
    if (!fade) return fade.error();
    variant.fade = (*fade)->value;
  } else {
    variant.fade = kUnusedFade;
  }
  if (family->value == Family::cellular) {
    const auto feature = axis(features(), parts[next++], "feature");
    if (!feature) return feature.error();
    variant.cellular.feature = (*feature)->value;
    const auto metric = axis(metrics(), parts[next++], "metric");
    if (!metric) return metric.error();
    variant.cellular.metric = (*metric)->value;
  }
  const auto split = axis(splits(), parts[next++], "split");
  if (!split) return split.error();
  variant.split = (*split)->value;
  if (family->value == Family::cellular && parts.size() > next && !parts[next].empty() &&
      parts[next][0] == 'j') {
    const std::string_view text = parts[next++].substr(1);
    double jitter = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), jitter);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() ||
        formatNumber(jitter) != text || !kJitterRange.contains(jitter) || jitter == 1.0) {
      return usageError(shown +
                        ": jitter suffix must be j0 to j1 in shortest decimals, e.g. "
                        "j0.5 (jitter 1 has no suffix)");
    }
    variant.cellular.jitter = jitter;
  }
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
  if (std::string refusal = familyRefusal(variant); !refusal.empty()) {
    return usageError(std::move(refusal));
  }
  NG_TRY(validateShaping(variant));
  if (std::string refusal = splitRefusal(variant); !refusal.empty()) {
    return usageError(std::move(refusal));
  }
  return okStatus();
}

}  // namespace noisegen
