// Points for `noisegen eval`: one point per line, `dim` numbers separated by
// spaces, tabs or commas; `#` starts a comment; blank lines are skipped.
#pragma once

#include <cstddef>
#include <istream>
#include <string_view>
#include <vector>

#include <glm/vec4.hpp>

#include "util/result.h"

namespace noisegen::io {

// At most this many points, and characters per line: bounded memory for any
// input (a stream without newlines, /dev/zero).
inline constexpr std::size_t kMaxPoints = std::size_t{1} << 24;
inline constexpr std::size_t kMaxPointLine = 4096;

// Any malformed line (wrong count, not a number, NaN, infinite, beyond +-1e9,
// too long) fails the whole batch with "<source> line N: <why>"; nothing
// partial is returned.
Result<std::vector<glm::dvec4>> parsePoints(std::istream& in, int dim, std::string_view source);

}  // namespace noisegen::io
