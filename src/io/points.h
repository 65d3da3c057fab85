// Points for `noisegen eval`: one point per line, `dim` numbers separated by
// spaces, tabs or commas; `#` starts a comment; blank lines are skipped.
#pragma once

#include <istream>
#include <string_view>
#include <vector>

#include <glm/vec4.hpp>

#include "util/result.h"

namespace noisegen::io {

// Any malformed line (wrong count, not a number, NaN or infinite) fails the
// whole batch with "<source> line N: <why>"; nothing partial is returned.
Result<std::vector<glm::dvec4>> parsePoints(std::istream& in, int dim, std::string_view source);

}  // namespace noisegen::io
