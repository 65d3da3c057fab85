// The encoding fields of `noisegen render` (exr-compression, half,
// bit-depth, range, atlas, normal-map, normal-convention), read and checked
// against the outputs and the variant before any work: an option that would
// do nothing for the chosen outputs is refused with the reason, never
// ignored. Errors name fields as {name}.
#pragma once

#include <string>
#include <vector>

#include "request/fields.h"
#include "run/output_options.h"
#include "run/plane.h"
#include "util/result.h"
#include "variant/variant.h"

namespace noisegen {

// Whether `variant` renders a colour (a pattern), which integer outputs
// write as sRGB.
bool rendersColour(const Variant& variant);

Result<OutputOptions> outputOptionsFromFields(const Fields& fields, const Variant& variant,
                                              const Plane& plane,
                                              const std::vector<std::string>& outputs);

}  // namespace noisegen
