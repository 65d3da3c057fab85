// `noisegen emit` as a library: one variant to GLSL, SPIR-V or a C header,
// with its binding metadata and the templates it read (for depfiles); and the
// manifest of a batch emit.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compile/compile.h"
#include "gen/generate.h"
#include "gen/template_source.h"
#include "util/result.h"
#include "variant/variant.h"

namespace noisegen {

enum class EmitFormat { glsl, spirv, cHeader };

// .glsl / .comp -> glsl, .spv -> spirv, .h -> cHeader.
std::optional<EmitFormat> emitFormatFromPath(const std::filesystem::path& path);
std::optional<EmitFormat> findEmitFormat(std::string_view name);  // glsl, spirv, c-header
std::optional<TargetEnv> findTargetEnv(std::string_view name);    // vulkan1.0 .. vulkan1.3

struct EmitRequest {
  Variant variant;
  GlslOptions glsl;
  EmitFormat format = EmitFormat::glsl;
  CompileOptions compile;
  std::string arrayName;  // C header; empty: defaultArrayName()
};

struct Emitted {
  std::string content;                 // the file's bytes
  std::string metadata;                // bindingMetadata() JSON
  std::vector<std::string> templates;  // template names read, in order
};

Status checkEmitRequest(const EmitRequest& request);

Result<Emitted> emitVariant(const EmitRequest& request, const TemplateSource& source);

struct ManifestEntry {
  EmitRequest request;
  std::string output;    // relative paths are relative to the working folder
  std::string metadata;  // optional path for the JSON metadata
};

// {"outputs": [{"spec": "...", "output": "x.spv", "as": "shader"|"library",
//   "format": "glsl"|"spirv"|"c-header", "name": "...", "prefix": "...",
//   "target_env": "vulkan1.1", "optimize": true, "json": "x.json"}, ...]}
// Errors name the source and the entry: "m.json: outputs[2].spec: ...".
Result<std::vector<ManifestEntry>> parseManifest(std::string_view text, std::string_view source);

}  // namespace noisegen
