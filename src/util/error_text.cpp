#include "util/error_text.h"

namespace noisegen {
namespace {

bool isFieldCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
}

}  // namespace

std::string plainFieldName(std::string_view name) { return std::string(name); }

std::string spellFields(std::string_view message, const FieldSpelling& spell) {
  std::string out;
  out.reserve(message.size());
  std::size_t i = 0;
  while (i < message.size()) {
    const std::size_t open = message.find('{', i);
    if (open == std::string_view::npos) break;
    std::size_t close = open + 1;
    while (close < message.size() && isFieldCharacter(message[close])) ++close;
    out.append(message.substr(i, open - i));
    if (close < message.size() && message[close] == '}' && close > open + 1 &&
        message[open + 1] >= 'a' && message[open + 1] <= 'z') {
      out += spell(message.substr(open + 1, close - open - 1));
      i = close + 1;
    } else {
      out += '{';
      i = open + 1;
    }
  }
  out.append(message.substr(std::min(i, message.size())));
  return out;
}

std::string quoteToken(std::string_view text) {
  constexpr std::size_t kLength = 40;
  // Control bytes (a NUL, an escape sequence) are shown, not sent to the
  // terminal.
  std::string shown;
  for (char c : text.substr(0, kLength)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) {
      const char* digits = "0123456789abcdef";
      shown += std::string("\\x") + digits[byte >> 4] + digits[byte & 15];
    } else {
      shown += c;
    }
  }
  if (text.size() <= kLength) return "'" + shown + "'";
  return "'" + shown + "...' (" + std::to_string(text.size()) + " characters)";
}

std::string plainText(const Error& error) { return spellFields(error.message, plainFieldName); }

}  // namespace noisegen
