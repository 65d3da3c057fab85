#include "request/lookup_request.h"

#include "request/numbers.h"
#include "request/variant_request.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

// Why `name` does nothing for `split`, or "" when the split reads it.
std::string unread(const SplitInfo& split, std::string_view name) {
  const std::string prefix = field(name) + ": split '" + std::string(split.name) + "' ";
  if (!split.readsTextures) {
    // The lookup textures' format is not the output's: say which field is.
    const bool half = name == "texture-format" && findField(Command::render, "half") != nullptr;
    return prefix + "reads no lookup textures" +
           (half ? " (half-float output channels: " + field("half") + ")" : "");
  }
  if (name == "texels-per-unit" && !split.readsTexelDensity) {
    return prefix + "indexes its tables per entry; they are not sampled per lattice unit";
  }
  if (name == "table-layout" && !split.readsTableLayout) return prefix + "reads no tables";
  return "";
}

}  // namespace

Result<SplitOptions> splitOptionsFromFields(const Fields& fields, const Variant& variant) {
  const SplitInfo& split = info(variant.split);
  for (std::string_view name : {"texels-per-unit", "texture-format", "table-layout", "lookup"}) {
    if (!fields.given(name)) continue;
    if (std::string why = unread(split, name); !why.empty()) return usageError(why);
  }
  SplitOptions out;
  if (findField(fields.command(), "texels-per-unit") != nullptr) {
    auto k = parseInteger(fields.text("texels-per-unit"), "texels-per-unit", kMinTexelsPerUnit,
                          kMaxTexelsPerUnit);
    if (!k) return k.error();
    out.texelsPerUnit = static_cast<int>(*k);
  }
  if (findField(fields.command(), "texture-format") != nullptr) {
    auto format = findNamed(textureFormats(), fields.text("texture-format"), "texture-format",
                            "texture format");
    if (!format) return format.error();
    out.format = (*format)->value;
  }
  auto layout =
      findNamed(tableLayouts(), fields.text("table-layout"), "table-layout", "table layout");
  if (!layout) return layout.error();
  out.tableLayout = (*layout)->value;
  return out;
}

Result<VariantAndLookups> variantAndLookupsFromFields(const Fields& fields) {
  auto variant = variantFromFields(fields);
  if (!variant) return variant.error();
  auto split = splitOptionsFromFields(fields, *variant);
  if (!split) return split.error();
  if (auto lookups = lookupsFor(*variant, *split); !lookups) return lookups.error();
  return VariantAndLookups{*variant, *split};
}

}  // namespace noisegen
