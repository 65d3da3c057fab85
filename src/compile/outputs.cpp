#include "compile/outputs.h"

#include <cstdio>

namespace noisegen {
namespace {

// Make and Ninja both read "\ ", "\#", "\:" and "$$" in a depfile as a
// space, '#', ':' and '$' (checked with both: tests/cli/depfile_test.sh).
std::string escapeMakePath(std::string_view path) {
  std::string out;
  for (char c : path) {
    if (c == ' ' || c == '#' || c == ':') out += '\\';
    if (c == '$') out += '$';
    out += c;
  }
  return out;
}

}  // namespace

std::string defaultArrayName(std::string_view canonicalName) {
  std::string out = "ng_";
  for (char c : canonicalName) out += c == '-' ? '_' : c;
  return out;
}

bool isCIdentifier(std::string_view name) {
  if (name.empty()) return false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    const bool digit = c >= '0' && c <= '9';
    if (!letter && !(digit && i > 0)) return false;
  }
  return true;
}

std::string cHeader(const SpirvModule& module, std::string_view name, std::string_view comment) {
  const std::string array(name);
  std::string guard;
  for (char c : array) guard += static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
  guard += "_H";
  std::string out(comment);
  out += "#ifndef " + guard + "\n#define " + guard + "\n\n#include <stdint.h>\n\n";
  out += "static const uint32_t " + array + "[] = {";
  for (std::size_t i = 0; i < module.words.size(); ++i) {
    char word[16];
    std::snprintf(word, sizeof word, "0x%08x", module.words[i]);
    out += i % 8 == 0 ? "\n    " : " ";
    out += word;
    out += ',';
  }
  out += "\n};\n\n";
  out += "/* Size of " + array + " in bytes, as vkCreateShaderModule's codeSize wants. */\n";
  out += "static const uint32_t " + array +
         "_size = " + std::to_string(module.words.size() * sizeof(std::uint32_t)) + "u;\n\n";
  out += "#endif\n";
  return out;
}

bool canNameInDepfile(std::string_view path) {
  return path.find_first_of("\n\r\t") == std::string_view::npos;
}

std::string makeDepfile(const std::vector<std::string>& targets,
                        const std::vector<std::string>& dependencies) {
  std::string out;
  for (const std::string& target : targets)
    out += (out.empty() ? "" : " ") + escapeMakePath(target);
  out += ":";
  for (const std::string& dependency : dependencies) out += " \\\n  " + escapeMakePath(dependency);
  out += "\n";
  for (const std::string& dependency : dependencies)
    out += "\n" + escapeMakePath(dependency) + ":\n";
  return out;
}

}  // namespace noisegen
