#include "request/numbers.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace noisegen {
namespace {

template <typename Number>
bool parseWhole(std::string_view text, Number& out) {
  if (text.empty()) return false;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

std::string prefix(std::string_view fieldName) { return field(fieldName) + " "; }

}  // namespace

Result<std::int64_t> parseInteger(std::string_view text, std::string_view fieldName,
                                  std::int64_t min, std::int64_t max) {
  const std::string range = std::to_string(min) + " to " + std::to_string(max);
  std::int64_t value = 0;
  if (!parseWhole(text, value)) {
    // Digits too many for 64 bits are still a number, only out of range.
    const bool digits = !text.empty() && text.find_first_not_of("-0123456789") == text.npos;
    return usageError(prefix(fieldName) + quoteToken(text) + ": " +
                      (digits ? "must be " : "not a whole number; must be ") + range);
  }
  if (value < min || value > max) {
    return usageError(prefix(fieldName) + std::string(text) + ": must be " + range);
  }
  return value;
}

Result<double> parseNumber(std::string_view text, std::string_view fieldName) {
  double value = 0;
  if (!parseWhole(text, value)) {
    return usageError(prefix(fieldName) + quoteToken(text) + ": not a number");
  }
  if (!std::isfinite(value)) {
    return usageError(prefix(fieldName) + std::string(text) + ": must be finite");
  }
  if (std::abs(value) < double(std::numeric_limits<float>::min())) value = 0.0;
  return value;
}

Result<glm::dvec4> parseVector(std::string_view text, std::string_view fieldName,
                               int maxComponents) {
  glm::dvec4 out{0.0};
  const std::string shape = maxComponents == 3 ? "x,y,z" : "x,y[,z[,w]]";
  std::size_t start = 0;
  int count = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view part = text.substr(start, comma - start);
    if (count == maxComponents) {
      return usageError(prefix(fieldName) + quoteToken(text) + ": at most " +
                        std::to_string(maxComponents) + " components (" + shape + ")");
    }
    auto value = parseNumber(part, fieldName);
    if (!value) {
      return usageError(prefix(fieldName) + quoteToken(text) + ": component " +
                        std::to_string(count + 1) + " " + quoteToken(part) +
                        " is not a finite number (expected " + shape + ")");
    }
    out[count++] = *value;
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

Result<glm::ivec2> parseSize(std::string_view text, std::string_view fieldName, int maxSide) {
  const std::size_t x = text.find('x');
  glm::ivec2 size{0, 0};
  const std::string range = "1 to " + std::to_string(maxSide);
  if (x == std::string_view::npos || !parseWhole(text.substr(0, x), size.x) ||
      !parseWhole(text.substr(x + 1), size.y)) {
    return usageError(prefix(fieldName) + quoteToken(text) +
                      ": expected WxH, e.g. 512x512, each side " + range);
  }
  if (size.x < 1 || size.y < 1 || size.x > maxSide || size.y > maxSide) {
    return usageError(prefix(fieldName) + std::string(text) + ": each side must be " + range);
  }
  return size;
}

Result<bool> parseFlag(std::string_view text, std::string_view fieldName) {
  if (text == "true") return true;
  if (text == "false") return false;
  return usageError(prefix(fieldName) + quoteToken(text) + ": must be true or false");
}

}  // namespace noisegen
