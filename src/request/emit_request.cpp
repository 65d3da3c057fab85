#include "request/emit_request.h"

#include "gen/forms.h"
#include "gen/library_form.h"
#include "io/output_paths.h"
#include "request/lookup_request.h"
#include "request/manifest.h"
#include "request/numbers.h"
#include "request/variant_request.h"
#include "util/error_text.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

Result<int> binding(const Fields& fields, std::string_view name, int limit) {
  if (!fields.given(name)) return -1;
  auto value = parseInteger(fields.text(name), name, 0, limit);
  if (!value) return value.error();
  return static_cast<int>(*value);
}

Result<EmitFormat> formatOf(const Fields& fields, const std::string& output) {
  if (fields.given("format")) {
    auto format = findNamed(emitFormats(), fields.text("format"), "format", "format");
    if (!format) return format.error();
    return (*format)->value;
  }
  if (output == "-") return EmitFormat::glsl;
  if (auto format = emitFormatFromPath(output)) return *format;
  return usageError(field("output") + " " + quoteToken(output) +
                    ": cannot tell the format from the extension (.glsl, .comp, .spv, .h); give " +
                    field("format"));
}

// --set and --binding (library form): "N" for the first resource (set: all
// of them), or NAME=N[,NAME=N...] for each by name (gen/library_form.h).
Status readPlacement(const Fields& fields, std::string_view name, const Variant& variant,
                     GlslOptions& glsl) {
  if (!fields.given(name)) return okStatus();
  const std::string text = fields.text(name);
  const bool set = name == "set";
  const int limit = set ? 31 : kMaxBinding;
  if (glsl.form != ShaderForm::library) {
    return usageError(field(name) + ": places the library form's resources; for " + field("as") +
                      " shader use " + field("tables-set") + ", " + field("tables-binding") +
                      " and " + field("lookup-binding"));
  }
  const std::string legacy = set                              ? "tables-set"
                             : fields.given("tables-binding") ? "tables-binding"
                                                              : "lookup-binding";
  if (fields.given(legacy)) {
    return usageError(field(name) + "/" + field(legacy) +
                      ": both place the same resources; give one");
  }
  const std::vector<LibraryResource> resources = libraryResources(variant, glsl);
  std::string names;
  for (const LibraryResource& r : resources) names += (names.empty() ? "" : ", ") + r.name;
  if (resources.empty()) {
    return usageError(field(name) + ": " + canonicalName(variant) +
                      " reads no buffers or textures, so there is nothing to place");
  }
  if (text.find('=') == std::string::npos) {
    auto value = parseInteger(text, name, 0, limit);
    if (!value) return value.error();
    if (set) {
      glsl.tablesSet = static_cast<int>(*value);
    } else if (usesTables(variant)) {
      glsl.tablesBinding = static_cast<int>(*value);
    } else {
      glsl.lookupBinding = static_cast<int>(*value);
    }
    return okStatus();
  }
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
    const std::size_t equals = item.find('=');
    const std::string resource = item.substr(0, equals);
    bool known = false;
    for (const LibraryResource& r : resources) known = known || r.name == resource;
    if (equals == std::string::npos || !known) {
      return usageError(field(name) + " " + quoteToken(item) +
                        ": expected NAME=N with NAME one of " + "the library's resources (" +
                        names + ")");
    }
    auto value = parseInteger(item.substr(equals + 1), name, 0, limit);
    if (!value) return value.error();
    (set ? glsl.sets : glsl.bindings)[resource] = static_cast<int>(*value);
    if (!set && resource == "tables") glsl.tablesBinding = static_cast<int>(*value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return okStatus();
}

Status readPlacements(const Fields& fields, const Variant& variant, GlslOptions& glsl) {
  NG_TRY(readPlacement(fields, "set", variant, glsl));
  NG_TRY(readPlacement(fields, "binding", variant, glsl));
  // Two resources in one place would alias.
  const std::vector<LibraryResource> resources = libraryResources(variant, glsl);
  for (std::size_t i = 0; i < resources.size(); ++i) {
    for (std::size_t j = i + 1; j < resources.size(); ++j) {
      if (resources[i].set == resources[j].set && resources[i].binding == resources[j].binding) {
        return usageError(field("binding") + ": " + resources[i].name + " and " +
                          resources[j].name + " would both be at set " +
                          std::to_string(resources[i].set) + ", binding " +
                          std::to_string(resources[i].binding));
      }
    }
  }
  return okStatus();
}

Status readGlslOptions(const Fields& fields, const Variant& variant, GlslOptions& glsl) {
  auto form = findNamed(emittedForms(), fields.text("as"), "as", "form");
  if (!form) return form.error();
  glsl.form = (*form)->value;
  // The render shader for GPUs (run/render_form.h); no device, so no auto.
  if (const std::string renderForm = fields.text("render-form"); renderForm == "gpu") {
    if (glsl.form != ShaderForm::shader) {
      return usageError(field("render-form") + " gpu: a render shader's form; " + field("as") +
                        " library has none");
    }
    glsl.form = ShaderForm::gpuShader;
  } else if (renderForm != "runs") {
    return usageError(field("render-form") + " " + quoteToken(renderForm) +
                      ": unknown render form for emit (allowed: runs, gpu)");
  }
  if (fields.given("prefix") && glsl.form != ShaderForm::library) {
    return usageError(field("prefix") + " " + quoteToken(fields.text("prefix")) +
                      ": names the library form's functions; " + field("as") +
                      " shader defines none");
  }
  glsl.prefix = fields.text("prefix");
  auto set = parseInteger(fields.text("tables-set"), "tables-set", 0, 31);
  if (!set) return set.error();
  glsl.tablesSet = static_cast<int>(*set);
  auto tables = binding(fields, "tables-binding", kMaxBinding);
  if (!tables) return tables.error();
  glsl.tablesBinding = *tables;
  auto lookups = binding(fields, "lookup-binding", kMaxBinding);
  if (!lookups) return lookups.error();
  glsl.lookupBinding = *lookups;
  auto split = splitOptionsFromFields(fields, variant);
  if (!split) return split.error();
  glsl.tableLayout = split->tableLayout;
  return readPlacements(fields, variant, glsl);
}

}  // namespace

Result<ManifestEntry> emitEntryFromFields(const Fields& fields) {
  ManifestEntry entry;
  auto variant = variantFromFields(fields);
  if (!variant) return variant.error();
  EmitRequest& request = entry.request;
  request.variant = *variant;
  NG_TRY(readGlslOptions(fields, request.variant, request.glsl));
  entry.output = fields.text("output");
  if (entry.output.empty()) {
    return usageError(field("output") + ": an output file is required (or " + field("manifest") +
                      " FILE)");
  }
  auto format = formatOf(fields, entry.output);
  if (!format) return format.error();
  request.format = *format;
  auto target = findNamed(targetEnvs(), fields.text("target-env"), "target-env", "target");
  if (!target) return target.error();
  request.compile.target = (*target)->value;
  request.compile.optimize = fields.given("optimize");
  request.arrayName = fields.text("name");
  NG_TRY(checkEmitRequest(request));
  entry.metadata = fields.text("json");
  NG_TRY(io::checkOutputPath(entry.output, "output"));
  if (!entry.metadata.empty()) NG_TRY(io::checkOutputPath(entry.metadata, "json"));
  return entry;
}

Result<std::vector<ManifestEntry>> parseManifest(std::string_view text, std::string_view source) {
  auto items = manifestEntries(text, source, "outputs", Command::emit,
                               [](const FieldInfo& info) { return info.inManifest; });
  if (!items) return items.error();
  std::vector<ManifestEntry> entries;
  for (const ManifestEntryFields& item : *items) {
    auto entry = emitEntryFromFields(item.fields);
    if (!entry) return entryError(item, entry.error());
    entries.push_back(std::move(*entry));
  }
  return entries;
}

}  // namespace noisegen
