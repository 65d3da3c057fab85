#include "run/emit.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <tuple>

#include "compile/outputs.h"
#include "gen/metadata.h"
#include "gen/split_glsl.h"
#include "util/error_text.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

std::string lowerExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

std::string spirvBytes(const SpirvModule& module) {
  std::string bytes(module.words.size() * sizeof(std::uint32_t), '\0');
  std::memcpy(bytes.data(), module.words.data(), bytes.size());
  return bytes;
}

constexpr std::array kEmitFormats{
    EmitFormatInfo{EmitFormat::glsl, "glsl", "GLSL source"},
    EmitFormatInfo{EmitFormat::spirv, "spirv", "SPIR-V binary"},
    EmitFormatInfo{EmitFormat::cHeader, "c-header", "a C header holding the SPIR-V words"},
};

constexpr std::array kTargetEnvs{
    TargetEnvInfo{TargetEnv::vulkan1_0, "vulkan1.0", "Vulkan 1.0, SPIR-V 1.0"},
    TargetEnvInfo{TargetEnv::vulkan1_1, "vulkan1.1", "Vulkan 1.1, SPIR-V 1.3"},
    TargetEnvInfo{TargetEnv::vulkan1_2, "vulkan1.2", "Vulkan 1.2, SPIR-V 1.5"},
    TargetEnvInfo{TargetEnv::vulkan1_3, "vulkan1.3", "Vulkan 1.3, SPIR-V 1.6"},
};

// C and C++ keywords, which a header's array cannot be named.
constexpr std::array<std::string_view, 44> kCKeywords{
    "auto",     "break",    "case",   "char",     "const",    "continue", "default",  "do",
    "double",   "else",     "enum",   "extern",   "float",    "for",      "goto",     "if",
    "inline",   "int",      "long",   "register", "restrict", "return",   "short",    "signed",
    "sizeof",   "static",   "struct", "switch",   "typedef",  "union",    "unsigned", "void",
    "volatile", "while",    "bool",   "class",    "delete",   "new",      "operator", "private",
    "public",   "template", "this",   "virtual"};

// glslang reads identifiers of at most 1024 characters; the longest name
// the library adds to the prefix is "noise4_cell" and its guard macro.
constexpr std::size_t kMaxPrefix = 1000;

Status checkArrayName(const EmitRequest& request) {
  if (request.arrayName.empty()) return okStatus();
  const std::string shown = field("name") + " " + quoteToken(request.arrayName);
  if (request.format != EmitFormat::cHeader) {
    return usageError(shown + ": names the C header's array, and the output is " +
                      std::string(kEmitFormats[static_cast<std::size_t>(request.format)].name));
  }
  if (!isCIdentifier(request.arrayName)) return usageError(shown + ": must be a C identifier");
  for (std::string_view keyword : kCKeywords) {
    if (request.arrayName == keyword) return usageError(shown + ": is a C/C++ keyword");
  }
  return okStatus();
}

Status checkPrefix(const GlslOptions& glsl) {
  const std::string shown = field("prefix") + " " + quoteToken(glsl.prefix);
  if (glsl.form != ShaderForm::library) {
    if (glsl.prefix == "ng_") return okStatus();
    return usageError(shown + ": names the library form's functions; " + field("as") +
                      " shader defines none");
  }
  if (!isCIdentifier(glsl.prefix)) return usageError(shown + ": must be a GLSL identifier prefix");
  if (glsl.prefix.rfind("gl_", 0) == 0) {
    return usageError(shown + ": GLSL reserves names that start with gl_");
  }
  if (glsl.prefix.find("__") != std::string::npos) {
    return usageError(shown + ": GLSL reserves names that contain __");
  }
  if (glsl.prefix.size() > kMaxPrefix) {
    return usageError(field("prefix") + ": " + std::to_string(glsl.prefix.size()) +
                      " characters; at most " + std::to_string(kMaxPrefix) +
                      " (glslang reads identifiers of up to 1024)");
  }
  return okStatus();
}

// Every binding the shader declares is its own: the form's (output buffer,
// points), the tables uniform buffer and the lookup textures.
Status checkBindings(const Variant& variant, const GlslOptions& glsl) {
  if (glsl.tablesSet < 0 || glsl.tablesSet > 31) {
    return usageError(field("tables-set") + " " + std::to_string(glsl.tablesSet) +
                      ": must be 0 to 31");
  }
  const bool tables = usesTables(variant);
  const int lookups = static_cast<int>(lookupTextureNames(variant, glsl.tableLayout).size());
  if (glsl.tablesBinding >= 0 && !tables) {
    return usageError(
        field("tables-binding") + ": " + canonicalName(variant) +
        " reads no tables uniform buffer" +
        (lookups > 0 ? "; " + field("lookup-binding") + " places its lookup textures" : ""));
  }
  if (glsl.lookupBinding >= 0 && lookups == 0) {
    return usageError(field("lookup-binding") + ": " + canonicalName(variant) +
                      " reads no lookup textures");
  }
  if (glsl.tablesSet != 0 && !tables && lookups == 0) {
    return usageError(field("tables-set") + ": " + canonicalName(variant) +
                      " reads no tables or lookup textures");
  }
  const int own = glsl.tablesSet == 0 ? tablesBinding(glsl.form) : 0;
  const int tablesAt = glsl.tablesBinding >= 0 ? glsl.tablesBinding : tablesBinding(glsl.form);
  const int lookupsAt = lookupBinding(glsl);
  for (auto [name, at, count] : {std::tuple{"tables-binding", tablesAt, tables ? 1 : 0},
                                 {"lookup-binding", lookupsAt, lookups}}) {
    if (count == 0) continue;
    if (at < 0 || at + count - 1 > kMaxBinding) {
      return usageError(field(name) + " " + std::to_string(at) + ": must be 0 to " +
                        std::to_string(kMaxBinding - count + 1));
    }
    if (at < own) {
      return usageError(field(name) + " " + std::to_string(at) + ": bindings 0 to " +
                        std::to_string(own - 1) + " of set 0 are the " +
                        std::string(info(glsl.form).name) + "'s own (" +
                        std::string(info(glsl.form).bindings[0].block) + ")");
    }
  }
  if (tables && lookups > 0 && tablesAt >= lookupsAt && tablesAt < lookupsAt + lookups) {
    return usageError(field("tables-binding") + " " + std::to_string(tablesAt) +
                      ": the lookup textures take bindings " + std::to_string(lookupsAt) + " to " +
                      std::to_string(lookupsAt + lookups - 1));
  }
  return okStatus();
}

}  // namespace

std::span<const EmitFormatInfo> emitFormats() { return kEmitFormats; }
std::span<const TargetEnvInfo> targetEnvs() { return kTargetEnvs; }

std::optional<EmitFormat> emitFormatFromPath(const std::filesystem::path& path) {
  const std::string extension = lowerExtension(path);
  if (extension == ".glsl" || extension == ".comp") return EmitFormat::glsl;
  if (extension == ".spv") return EmitFormat::spirv;
  if (extension == ".h") return EmitFormat::cHeader;
  return std::nullopt;
}

Status checkEmitRequest(const EmitRequest& request) {
  NG_TRY(validate(request.variant));
  const GlslOptions& glsl = request.glsl;
  const bool library = glsl.form == ShaderForm::library;
  if (library && request.format != EmitFormat::glsl) {
    return usageError(field("as") + " library: a library is GLSL to #include; use " +
                      field("format") + " glsl (SPIR-V and C headers need " + field("as") +
                      " shader)");
  }
  NG_TRY(checkArrayName(request));
  NG_TRY(checkPrefix(glsl));
  return checkBindings(request.variant, glsl);
}

Result<Emitted> emitVariant(const EmitRequest& request, const TemplateSource& source) {
  NG_TRY(checkEmitRequest(request));
  auto glsl = generateGlsl(request.variant, request.glsl, source);
  if (!glsl) return glsl.error();
  Emitted out;
  out.templates = glsl->templates;
  out.metadata = bindingMetadata(request.variant, request.glsl, request.compile.target);
  if (request.format == EmitFormat::glsl) {
    out.content = std::move(glsl->source);
    return out;
  }
  auto spirv = compileCompute(glsl->source, glsl->name, request.compile);
  if (!spirv) return spirv.error();
  if (request.format == EmitFormat::spirv) {
    out.content = spirvBytes(*spirv);
    return out;
  }
  const std::string name =
      request.arrayName.empty() ? defaultArrayName(glsl->name) : request.arrayName;
  const std::string comment =
      "/* Generated by noisegen " NOISEGEN_VERSION ": SPIR-V (" +
      targetEnvName(request.compile.target) + ") of variant " + glsl->name +
      ".\n   Reproduce with: " + reproduceCommand(request.variant, request.glsl) +
      " --format c-header --name " + name + " */\n";
  out.content = cHeader(*spirv, name, comment);
  return out;
}

}  // namespace noisegen
