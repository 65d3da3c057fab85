#include "io/points.h"

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include "run/limits.h"
#include "util/error_text.h"

namespace noisegen::io {
namespace {

bool isSeparator(char c) {
  // '\r' too, so files written on Windows parse the same.
  return c == ' ' || c == '\t' || c == ',' || c == '\r';
}

std::string plural(int count, const char* noun) {
  return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

// The whole token must be one finite double.
Result<double> parseNumber(std::string_view token, const std::string& where) {
  std::string_view digits = token;
  // from_chars takes no leading '+', which people write; "+-1" stays invalid.
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+') {
    digits.remove_prefix(1);
  }
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  const std::string quoted = quoteToken(token);
  if (ec == std::errc::result_out_of_range) {
    return usageError(where + quoted + " is out of range for a double");
  }
  if (ec != std::errc() || end != digits.data() + digits.size()) {
    return usageError(where + quoted + " is not a number");
  }
  if (!std::isfinite(value)) return usageError(where + quoted + " is not finite");
  // Beyond this the lattice cell leaves int32 and every point would hash the
  // same (docs/cli.md).
  if (std::abs(value) > kMaxCoordinate) {
    return usageError(where + quoted + " is outside +-1e9 lattice units");
  }
  return value;
}

}  // namespace

Result<std::vector<glm::dvec4>> parsePoints(std::istream& in, int dim, std::string_view source) {
  if (dim < 1 || dim > 4) {
    return usageError(std::string(source) + ": dimension " + std::to_string(dim) +
                      " must be 1 to 4");
  }
  std::vector<glm::dvec4> points;
  std::vector<char> buffer(kMaxPointLine + 2);
  for (int number = 1;; ++number) {
    const std::string where = std::string(source) + " line " + std::to_string(number) + ": ";
    in.getline(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    if (in.fail() && !in.eof() && !in.bad() && in.gcount() == std::streamsize(buffer.size()) - 1) {
      return usageError(where + "longer than " + std::to_string(kMaxPointLine) + " characters");
    }
    if (in.gcount() == 0 && !in) break;
    // The delimiter counts in gcount() when one was read (not at the end).
    const auto count = static_cast<std::size_t>(in.gcount());
    std::string_view rest(buffer.data(), count > 0 && !in.eof() ? count - 1 : count);
    rest = rest.substr(0, rest.find('#'));

    glm::dvec4 point(0.0);
    int found = 0;
    while (true) {
      std::size_t start = 0;
      while (start < rest.size() && isSeparator(rest[start])) ++start;
      if (start == rest.size()) break;
      std::size_t stop = start;
      while (stop < rest.size() && !isSeparator(rest[stop])) ++stop;
      const std::string_view token = rest.substr(start, stop - start);
      rest.remove_prefix(stop);

      auto value = parseNumber(token, where);
      if (!value) return value.error();
      if (found < dim) point[found] = *value;
      ++found;
    }
    if (found == 0) continue;  // blank or comment-only
    if (found != dim) {
      return usageError(where + "expected " + plural(dim, "number") + ", found " +
                        std::to_string(found));
    }
    if (points.size() == kMaxPoints) {
      return usageError(std::string(source) + ": more than " + std::to_string(kMaxPoints) +
                        " points");
    }
    points.push_back(point);
    if (!in) break;
  }
  if (in.bad()) return runtimeError(std::string(source) + ": read error");
  return points;
}

}  // namespace noisegen::io
