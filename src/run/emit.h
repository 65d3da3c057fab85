// `noisegen emit` as a library: one variant to GLSL, SPIR-V or a C header,
// with its binding metadata and the templates it read (for depfiles).
// request/emit_request.h reads requests from flags or manifest entries;
// run/emit_job.h writes a batch of them.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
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

struct EmitFormatInfo {
  EmitFormat value;
  std::string_view name;  // glsl, spirv, c-header
  std::string_view description;
};
std::span<const EmitFormatInfo> emitFormats();

struct TargetEnvInfo {
  TargetEnv value;
  std::string_view name;  // vulkan1.0 .. vulkan1.3
  std::string_view description;
};
std::span<const TargetEnvInfo> targetEnvs();

// .glsl / .comp -> glsl, .spv -> spirv, .h -> cHeader.
std::optional<EmitFormat> emitFormatFromPath(const std::filesystem::path& path);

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

// The highest descriptor binding number an emitted shader may use
// (maxPerStageResources is at least 128 on every Vulkan device; 1023 leaves
// room for a user's own bindings around noisegen's).
inline constexpr int kMaxBinding = 1023;

// Everything emitVariant() would refuse, before any work: a library must be
// GLSL, --name only names a C header's array (not a keyword), --prefix only
// applies to the library form (not gl_..., not too long), and every binding
// is in range, used by the variant and distinct from the others. Errors
// name the field.
Status checkEmitRequest(const EmitRequest& request);

Result<Emitted> emitVariant(const EmitRequest& request, const TemplateSource& source);

// One output of an emit: what to emit and where, with its metadata path.
struct ManifestEntry {
  EmitRequest request;
  std::string output;    // relative paths are relative to the working folder; "-" is stdout
  std::string metadata;  // optional path for the JSON metadata
};

}  // namespace noisegen
