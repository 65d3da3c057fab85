#include "request/variant_request.h"

#include <array>
#include <charconv>

#include "request/numbers.h"
#include "util/error_text.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

constexpr std::array<std::string_view, 21> kVariantFields{
    "preset",       "dim",    "family",      "gradient",          "hash",
    "fade",         "split",  "seed",        "fractal",           "octaves",
    "lacunarity",   "gain",   "pattern",     "pattern-frequency", "pattern-strength",
    "pattern-axis", "period", "derivatives", "feature",           "metric",
    "jitter"};

template <typename Row>
Result<const Row*> named(const Fields& fields, std::span<const Row> rows, std::string_view name,
                         std::string_view what) {
  return findNamed(rows, fields.text(name), name, what);
}

// The axis value `name` names, when it was given.
template <typename Row, typename Value>
Status applyAxis(const Fields& fields, std::span<const Row> rows, std::string_view name,
                 Value& out) {
  if (!fields.given(name)) return okStatus();
  auto row = named(fields, rows, name, name);
  if (!row) return row.error();
  out = (*row)->value;
  return okStatus();
}

// "P" or "Px,Py[,...]": one period per axis of the variant, each checked
// against its hash.
Result<std::array<int, 4>> parsePeriod(const std::string& text, const Variant& variant) {
  const int dim = variant.dim;
  std::array<int, 4> period{0, 0, 0, 0};
  std::size_t start = 0;
  int count = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? comma : comma - start);
    if (count == 4) break;
    auto value = parseInteger(part, "period", 0, std::int64_t{1} << 31);
    if (value) NG_TRY(checkPeriodValue(variant, *value));
    if (!value) {
      return usageError(field("period") + " " + quoteToken(text) +
                        ": expected P or one whole number per axis (Px,Py,...), each 1 to the "
                        "hash's period");
    }
    period[static_cast<std::size_t>(count++)] = static_cast<int>(*value);
    if (comma == std::string::npos) {
      if (count == 1) period.fill(period[0]);
      if (count != 1 && count != dim) {
        return usageError(field("period") + " " + quoteToken(text) + ": give one period or " +
                          std::to_string(dim) + " (one per axis of dim " + std::to_string(dim) +
                          ")");
      }
      for (int axis = dim; axis < 4; ++axis) period[static_cast<std::size_t>(axis)] = 0;
      return period;
    }
    start = comma + 1;
  }
  return usageError(field("period") + " " + quoteToken(text) + ": at most 4 periods");
}

Result<double> number(const Fields& fields, std::string_view name) {
  return parseNumber(fields.text(name), name);
}

// The shaping fields given, applied over `base` (the preset's plain noise, or
// a canonical name's shaping when suggesting a combined name).
Status applyShaping(const Fields& fields, Variant& variant) {
  Shaping& s = variant.shaping;
  if (fields.given("pattern")) {
    auto pattern = named(fields, patterns(), "pattern", "pattern");
    if (!pattern) return pattern.error();
    if ((*pattern)->value != s.pattern) {
      s.pattern = (*pattern)->value;
      s.frequency = (*pattern)->defaultFrequency;
      s.strength = (*pattern)->defaultStrength;
    }
  }
  if (fields.given("fractal")) {
    auto fractal = named(fields, fractals(), "fractal", "fractal");
    if (!fractal) return fractal.error();
    s.fractal = (*fractal)->value;
  } else if (fields.given("pattern") && s.pattern == Pattern::marble &&
             s.fractal == Fractal::none) {
    s.fractal = Fractal::turbulence;  // marble is sin(x + turbulence)
  }
  for (std::string_view name : {"octaves", "lacunarity", "gain"}) {
    if (fields.given(name) && s.fractal == Fractal::none) {
      return usageError(field(name) + ": needs " + field("fractal") + " fbm, turbulence or ridged");
    }
  }
  if (fields.given("octaves")) {
    auto octaves = parseInteger(fields.text("octaves"), "octaves", std::int64_t(kOctaveRange.min),
                                std::int64_t(kOctaveRange.max));
    if (!octaves) return octaves.error();
    s.octaves = static_cast<int>(*octaves);
  }
  for (auto [name, target] : {std::pair{"lacunarity", &s.lacunarity},
                              {"gain", &s.gain},
                              {"pattern-frequency", &s.frequency},
                              {"pattern-strength", &s.strength}}) {
    if (!fields.given(name)) continue;
    auto value = number(fields, name);
    if (!value) return value.error();
    *target = *value;
  }
  for (std::string_view name : {"pattern-frequency", "pattern-strength"}) {
    if (fields.given(name) && s.pattern == Pattern::none) {
      return usageError(field(name) + ": needs " + field("pattern") + " wood or marble");
    }
  }
  if (fields.given("pattern-axis")) {
    const std::string axis = fields.text("pattern-axis");
    const std::size_t at = std::string_view("xyz").find(axis);
    if (axis.size() != 1 || at == std::string_view::npos) {
      return usageError(field("pattern-axis") + " " + quoteToken(axis) + ": must be x, y or z");
    }
    if (s.pattern != Pattern::wood) {
      return usageError(field("pattern-axis") + ": needs " + field("pattern") +
                        " wood (the axis its rings go around)");
    }
    s.patternAxis = static_cast<int>(at);
  }
  if (fields.given("period")) {
    auto period = parsePeriod(fields.text("period"), variant);
    if (!period) return period.error();
    s.period = *period;
  }
  if (fields.given("derivatives")) {
    auto on = parseFlag(fields.text("derivatives"), "derivatives");
    if (!on) return on.error();
    s.derivatives = *on;
  }
  return okStatus();
}

// Every field but spec, applied over `base`.
Result<Variant> applyFields(const Fields& fields, Variant variant) {
  if (fields.given("preset")) {
    auto preset = named(fields, presets(), "preset", "preset");
    if (!preset) return preset.error();
    variant.family = (*preset)->family;
    variant.gradient = (*preset)->gradient;
    variant.hash = (*preset)->hash;
    variant.fade = (*preset)->fade;
  }
  if (fields.given("dim")) {
    auto dim = parseInteger(fields.text("dim"), "dim", kMinDim, kMaxDim);
    if (!dim) return dim.error();
    variant.dim = static_cast<int>(*dim);
  }
  NG_TRY(applyAxis(fields, families(), "family", variant.family));
  // A family that does not take the preset's gradient set (cellular noise's
  // point sets) starts from its own first preset's set and hash.
  if (fields.given("family") && !fields.given("preset") && !fields.given("gradient") &&
      !info(variant.family).gradients.empty() && familyGradient(variant) == nullptr) {
    for (const Preset& preset : presets()) {
      if (preset.family != variant.family) continue;
      variant.gradient = preset.gradient;
      if (!fields.given("hash")) variant.hash = preset.hash;
      break;
    }
  }
  NG_TRY(applyAxis(fields, gradients(), "gradient", variant.gradient));
  NG_TRY(applyAxis(fields, hashes(), "hash", variant.hash));
  NG_TRY(applyAxis(fields, fades(), "fade", variant.fade));
  // A family without gradients or fades keeps the preset's gradient and fade
  // out of the variant; asking for one explicitly would do nothing, so it is
  // refused.
  const FamilyInfo& family = info(variant.family);
  if (family.gradients.empty()) {
    if (fields.given("gradient")) {
      return usageError(field("gradient") + " " + quoteToken(fields.text("gradient")) + ": " +
                        std::string(family.name) +
                        " noise has no gradients (its lattice points carry values)");
    }
    variant.gradient = kUnusedGradient;
  }
  if (!family.fades) {
    if (fields.given("fade")) {
      return usageError(field("fade") + " " + quoteToken(fields.text("fade")) + ": " +
                        std::string(family.name) + " noise has no fade " +
                        noFadeReason(family.value));
    }
    variant.fade = kUnusedFade;
  }
  NG_TRY(applyAxis(fields, splits(), "split", variant.split));
  for (std::string_view name : {"feature", "metric", "jitter"}) {
    if (fields.given(name) && variant.family != Family::cellular) {
      return usageError(field(name) + ": applies to " + field("family") + " cellular only");
    }
  }
  NG_TRY(applyAxis(fields, features(), "feature", variant.cellular.feature));
  NG_TRY(applyAxis(fields, metrics(), "metric", variant.cellular.metric));
  if (fields.given("jitter")) {
    auto jitter = number(fields, "jitter");
    if (!jitter) return jitter.error();
    if (!kJitterRange.contains(*jitter)) {
      return usageError(field("jitter") + " " + quoteToken(fields.text("jitter")) + ": must be " +
                        kJitterRange.text());
    }
    variant.cellular.jitter = *jitter;
  }
  if (fields.given("seed")) {
    auto seed = parseInteger(fields.text("seed"), "seed", 0, 4294967295);
    if (!seed) return seed.error();
    variant.seed = static_cast<std::uint32_t>(*seed);
  }
  NG_TRY(applyShaping(fields, variant));
  NG_TRY(validate(variant));
  return variant;
}

}  // namespace

std::span<const std::string_view> variantFieldNames() { return kVariantFields; }

Result<Variant> variantFromFields(const Fields& fields) {
  if (!fields.given("spec")) {
    auto preset = named(fields, presets(), "preset", "preset");
    if (!preset) return preset.error();
    return applyFields(fields, variantFromPreset(**preset, 3));
  }
  auto variant = parseVariant(fields.text("spec"));
  if (!variant) return variant.error();
  for (std::string_view name : kVariantFields) {
    if (!fields.given(name)) continue;
    const std::string given =
        field(name) + (findField(fields.command(), name)->kind == FieldKind::flag
                           ? std::string()
                           : " " + quoteToken(fields.text(name)));
    std::string message = given + ": cannot be combined with " + field("spec") +
                          " (the name fixes every axis and shaping option)";
    if (auto combined = applyFields(fields, *variant)) {
      message += "; for both, use " + field("spec") + " " + canonicalName(*combined);
    }
    return usageError(message);
  }
  return variant;
}

}  // namespace noisegen
