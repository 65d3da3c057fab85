// The variant a request names, read once from its fields (request/fields.h)
// whichever front end gave them: --spec, or --preset and --dim with any axis,
// seed or shaping field in place of the preset's.
#pragma once

#include <span>
#include <string_view>

#include "request/fields.h"
#include "util/result.h"
#include "variant/variant.h"

namespace noisegen {

// The fields that choose the variant (all but spec) and shape it.
std::span<const std::string_view> variantFieldNames();

// A canonical name fixes every axis and shaping option, so --spec with any
// of them is refused, naming both and the name that means what was asked
// for (docs/cli.md); the error names the field that was given.
Result<Variant> variantFromFields(const Fields& fields);

}  // namespace noisegen
