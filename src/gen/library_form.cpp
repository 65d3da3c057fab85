#include "gen/library_form.h"

#include <cctype>
#include <map>

#include "gen/split_glsl.h"

namespace noisegen {
namespace {

bool identifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

std::string upper(std::string text) {
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

// "n2_" -> "N2": the prefix of struct and block names (NgCell -> N2Cell).
std::string camel(const std::string& prefix) {
  std::string out = prefix;
  while (!out.empty() && out.back() == '_') out.pop_back();
  if (!out.empty()) out[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[0])));
  return out;
}

std::string trim(std::string text) {
  const std::size_t first = text.find_first_not_of(" \t");
  const std::size_t last = text.find_last_not_of(" \t");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

// The name a declaration `layout(...) uniform ... ;` gives its resource:
// a block's instance name (or the block's own when it has none), else the
// last identifier.
std::string declaredName(const std::string& declaration) {
  const std::size_t open = declaration.find('{');
  std::string tail = declaration;
  if (open != std::string::npos) {
    const std::size_t close = declaration.rfind('}');
    tail = close == std::string::npos ? std::string() : declaration.substr(close + 1);
    if (tail.find_first_not_of(" \t\n;") == std::string::npos) tail = declaration.substr(0, open);
  }
  std::string name;
  for (std::size_t i = 0; i < tail.size();) {
    if (identifierChar(tail[i]) && std::isdigit(static_cast<unsigned char>(tail[i])) == 0) {
      std::size_t end = i;
      while (end < tail.size() && identifierChar(tail[end])) ++end;
      name = tail.substr(i, end - i);
      i = end;
    } else {
      ++i;
    }
  }
  return name;
}

}  // namespace

std::string resourceName(const std::string& glslName) {
  std::string name = glslName.rfind("ng_", 0) == 0 ? glslName.substr(3) : glslName;
  for (const std::string suffix : {"_texture", "_table"}) {
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      name.resize(name.size() - suffix.size());
    }
  }
  return name;
}

std::vector<LibraryResource> libraryResources(const Variant& variant, const GlslOptions& options) {
  std::vector<LibraryResource> out;
  const int tablesAt = options.tablesBinding >= 0 ? options.tablesBinding : 0;
  int next = tablesAt;
  if (usesTables(variant)) out.push_back({"tables", "ng_tables", "uniform buffer", 0, next++});
  if (options.lookupBinding >= 0) next = options.lookupBinding;
  for (const std::string& texture : lookupTextureNames(variant, options.tableLayout)) {
    const std::string suffix = variant.split == Split::table ? "_table" : "_texture";
    out.push_back({texture, "ng_" + texture + suffix, "sampler2D", 0, next++});
  }
  for (LibraryResource& resource : out) {
    resource.set = options.tablesSet;
    if (auto it = options.sets.find(resource.name); it != options.sets.end()) {
      resource.set = it->second;
    }
    if (auto it = options.bindings.find(resource.name); it != options.bindings.end()) {
      resource.binding = it->second;
    }
  }
  return out;
}

std::string libraryGuard(const Variant& variant, const std::string& prefix) {
  std::string name = upper(canonicalName(variant));
  for (char& c : name) {
    if (!identifierChar(c)) c = '_';
  }
  return upper(prefix) + "LIBRARY_" + name;
}

std::string bindingComment(const Variant& variant, const GlslOptions& options) {
  const std::vector<LibraryResource> resources = libraryResources(variant, options);
  if (resources.empty()) return "// Bindings: none (this library reads no buffers or textures)\n";
  std::string out =
      "// Bindings (define the macros before the #include to move one; emit --set/--binding "
      "sets the defaults):\n";
  for (const LibraryResource& r : resources) {
    const std::string macro = "NG_" + upper(resourceName(r.glslName));
    out += "//   set " + std::to_string(r.set) + ", binding " + std::to_string(r.binding) + ": " +
           r.kind + " " + r.glslName + " (" + macro + "_SET, " + macro + "_BINDING)" +
           (r.kind == "sampler2D" ? "; texture '" + r.name + "' of `noisegen bake`" : "") + "\n";
  }
  return out;
}

std::string placeResources(const std::string& source, const GlslOptions& options) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t found = source.find("layout(", at);
    if (found == std::string::npos) break;
    const std::size_t close = source.find(')', found);
    // A block's declaration ends after its closing brace (and instance name).
    std::size_t end = source.find(';', close);
    const std::size_t brace = source.find('{', close);
    if (brace != std::string::npos && brace < end) end = source.find(';', source.find('}', brace));
    const std::size_t lineStart = source.rfind('\n', found) + 1;  // npos + 1 == 0
    std::string qualifiers = source.substr(found + 7, close - found - 7);
    const std::string declaration = source.substr(close + 1, end - close);
    const bool resource = (declaration.find("uniform") != std::string::npos ||
                           declaration.find("buffer") != std::string::npos) &&
                          qualifiers.find("binding") != std::string::npos;
    if (!resource || lineStart < at) {
      out += source.substr(at, close + 1 - at);
      at = close + 1;
      continue;
    }
    const std::string glslName = declaredName(declaration);
    const std::string macro = "NG_" + upper(resourceName(glslName));
    std::string defaults, placed;
    std::size_t start = 0;
    while (start <= qualifiers.size()) {
      const std::size_t comma = qualifiers.find(',', start);
      std::string item =
          trim(qualifiers.substr(start, comma == std::string::npos ? comma : comma - start));
      const std::size_t equals = item.find('=');
      const std::string key = trim(item.substr(0, equals));
      if (equals != std::string::npos && (key == "set" || key == "binding")) {
        const std::string value = trim(item.substr(equals + 1));
        const std::string name = macro + (key == "set" ? "_SET" : "_BINDING");
        const auto& overrides = key == "set" ? options.sets : options.bindings;
        const auto it = overrides.find(resourceName(glslName));
        const std::string chosen =
            it != overrides.end() ? std::to_string(it->second) : "(" + value + ")";
        // Already the resource's own macro (the tables'): the preamble set it.
        if (value != name) {
          defaults += "#ifndef " + name + "\n#define " + name + " " + chosen + "\n#endif\n";
        }
        item = key + " = " + name;
      }
      placed += (placed.empty() ? "" : ", ") + item;
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    out += source.substr(at, lineStart - at);
    out += defaults;
    out += source.substr(lineStart, found - lineStart) + "layout(" + placed + ")";
    at = close + 1;
  }
  out += source.substr(at);
  return out;
}

std::string prefixNames(const std::string& source, const std::string& prefix) {
  if (prefix == "ng_") return source;
  const std::string macros = upper(prefix);
  const std::string types = camel(prefix);
  std::string out;
  out.reserve(source.size() + source.size() / 8);
  std::size_t i = 0;
  while (i < source.size()) {
    const char c = source[i];
    const bool start = (std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_') &&
                       (i == 0 || !identifierChar(source[i - 1]));
    if (!start) {
      out += c;
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < source.size() && identifierChar(source[end])) ++end;
    const std::string token = source.substr(i, end - i);
    if (token.rfind("ng_", 0) == 0) {
      out += prefix + token.substr(3);
    } else if (token.rfind("NG_", 0) == 0) {
      out += macros + token.substr(3);
    } else if (token.size() > 2 && token.rfind("Ng", 0) == 0 &&
               std::isupper(static_cast<unsigned char>(token[2])) != 0) {
      out += types + token.substr(2);
    } else {
      out += token;
    }
    i = end;
  }
  return out;
}

}  // namespace noisegen
