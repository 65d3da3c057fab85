// Strict parsers for the text of request fields (command-line values,
// manifest keys): whole numbers are decimal (a leading zero never means
// octal), numbers are finite, and a bad token is quoted short. Errors name
// the field as "{name}" (util/result.h).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "util/error_text.h"
#include "util/result.h"

namespace noisegen {

// A whole number in [min, max], decimal: "017" is 17.
Result<std::int64_t> parseInteger(std::string_view text, std::string_view fieldName,
                                  std::int64_t min, std::int64_t max);

// A finite number. -0 reads as 0, and a magnitude below float's smallest
// normal number reads as 0: that is the value the GPU would see.
Result<double> parseNumber(std::string_view text, std::string_view fieldName);

// "x,y[,z[,w]]": 1 to `maxComponents` finite numbers; missing components 0.
Result<glm::dvec4> parseVector(std::string_view text, std::string_view fieldName,
                               int maxComponents = 4);

// "WxH", each side 1 to maxSide.
Result<glm::ivec2> parseSize(std::string_view text, std::string_view fieldName, int maxSide);

// "true" or "false" (flags given in a manifest as JSON booleans, or on the
// command line by their presence).
Result<bool> parseFlag(std::string_view text, std::string_view fieldName);

}  // namespace noisegen
