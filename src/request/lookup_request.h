// The lookup-texture options of a request (--texels-per-unit,
// --texture-format, --table-layout), read from its fields for the variant's
// split. A field the split does not read is refused with the reason, so a
// density given to the compute split is never silently ignored.
#pragma once

#include "request/fields.h"
#include "run/lookup_textures.h"
#include "util/result.h"
#include "variant/variant.h"

namespace noisegen {

Result<SplitOptions> splitOptionsFromFields(const Fields& fields, const Variant& variant);

// The variant (request/variant_request.h) and its lookup-texture options,
// with the textures' size limit checked (lookupsFor()).
struct VariantAndLookups {
  Variant variant;
  SplitOptions split;
};
Result<VariantAndLookups> variantAndLookupsFromFields(const Fields& fields);

}  // namespace noisegen
