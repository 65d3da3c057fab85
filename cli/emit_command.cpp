#include "cli/emit_command.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "cli/progress.h"
#include "compile/outputs.h"
#include "io/atomic_file.h"
#include "run/emit.h"
#include "run/lookup_textures.h"

namespace noisegen::cli {
namespace {

struct EmitOptions {
  VariantOptions variant;
  std::string as = "shader";
  std::string prefix = "ng_";
  std::string format;
  std::string output;
  std::string name;
  std::string targetEnv = "vulkan1.0";
  bool optimize = false;
  bool depfileNextToOutput = false;  // -MD
  std::string depfile;               // -MF
  std::string json;
  std::string templateDir;
  std::string manifest;
  int tablesSet = 0;
  int tablesBinding = -1;
  std::string tableLayout = "gems";
  std::string renderForm = "runs";
  bool timings = false;
};

using Clock = std::chrono::steady_clock;

// Writes a file only when its bytes change, so nothing downstream rebuilds;
// "-" is stdout.
Status writeOutput(const std::string& path, const std::string& content) {
  if (path == "-") {
    std::fwrite(content.data(), 1, content.size(), stdout);
    return okStatus();
  }
  auto written = io::writeFileIfChanged(path, content);
  if (!written) return written.error();
  return okStatus();
}

Result<std::string> readFile(const std::string& path, const std::string& option) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return usageError(option + " '" + path + "': cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Template names ("templates/x.glsl") as the files a build system can watch.
std::vector<std::string> templateFiles(const TemplateSource& source,
                                       const std::vector<std::string>& names) {
  std::vector<std::string> files;
  for (const std::string& name : names) {
    if (const auto path = source.pathOf(name)) files.push_back(path->string());
  }
  return files;
}

Result<EmitRequest> requestFromOptions(const EmitOptions& options) {
  auto variant = resolveVariant(options.variant);
  if (!variant) return variant.error();
  EmitRequest request;
  request.variant = *variant;
  if (options.as != "shader" && options.as != "library") {
    return usageError("--as '" + options.as + "': must be shader or library");
  }
  request.glsl.form = options.as == "library" ? ShaderForm::library : ShaderForm::shader;
  // The render shader for GPUs (run/render_form.h); no device, so no auto.
  if (options.renderForm == "gpu") {
    if (options.as == "library")
      return usageError("--render-form gpu: a render shader's form; not with --as library");
    request.glsl.form = ShaderForm::gpuShader;
  } else if (options.renderForm != "runs") {
    return usageError("--render-form '" + options.renderForm +
                      "': unknown render form for emit (allowed: runs, gpu)");
  }
  request.glsl.prefix = options.prefix;
  request.glsl.tablesSet = options.tablesSet;
  request.glsl.tablesBinding = options.tablesBinding;
  const auto layout = findTableLayout(options.tableLayout);
  if (!layout) {
    return usageError("--table-layout '" + options.tableLayout +
                      "': unknown layout (allowed: gems, plain)");
  }
  request.glsl.tableLayout = *layout;
  std::optional<EmitFormat> format;
  if (!options.format.empty()) {
    format = findEmitFormat(options.format);
    if (!format)
      return usageError("--format '" + options.format + "': must be glsl, spirv or c-header");
  } else {
    format = options.output == "-" ? EmitFormat::glsl : emitFormatFromPath(options.output);
    if (!format) {
      return usageError("-o '" + options.output +
                        "': cannot tell the format from the extension (.glsl, .comp, .spv, .h); "
                        "give --format");
    }
  }
  request.format = *format;
  const auto target = findTargetEnv(options.targetEnv);
  if (!target)
    return usageError("--target-env '" + options.targetEnv + "': must be vulkan1.0 to vulkan1.3");
  request.compile.target = *target;
  request.compile.optimize = options.optimize;
  request.arrayName = options.name;
  NG_TRY(checkEmitRequest(request));
  return request;
}

int runEmit(const EmitOptions& options) {
  if (options.manifest.empty() && options.output.empty()) {
    return reportError(usageError("-o: an output file is required (or --manifest FILE)"));
  }
  if (!options.manifest.empty() && !options.output.empty()) {
    return reportError(usageError("--manifest: give either --manifest or -o, not both"));
  }
  if (!options.manifest.empty() && !options.json.empty()) {
    return reportError(usageError("--json: with --manifest, give \"json\" per entry"));
  }
  TemplateSource source = TemplateSource::embedded();
  if (!options.templateDir.empty()) {
    std::error_code error;
    if (!std::filesystem::is_directory(std::filesystem::path(options.templateDir) / "templates",
                                       error)) {
      return reportError(
          usageError("--template-dir '" + options.templateDir + "': no templates/ folder in it"));
    }
    source = TemplateSource::directory(options.templateDir);
  }

  std::vector<ManifestEntry> entries;
  std::vector<std::string> extraDependencies;
  if (!options.manifest.empty()) {
    auto text = readFile(options.manifest, "--manifest");
    if (!text) return reportError(text.error());
    auto parsed = parseManifest(*text, options.manifest);
    if (!parsed) return reportError(parsed.error());
    entries = std::move(*parsed);
    extraDependencies.push_back(options.manifest);
  } else {
    auto request = requestFromOptions(options);
    if (!request) return reportError(request.error());
    entries.push_back({*request, options.output, options.json});
  }

  for (const ManifestEntry& entry : entries) {
    Status writable = checkOutputPath(entry.output, options.manifest.empty() ? "-o" : "output");
    if (writable && !entry.metadata.empty()) writable = checkOutputPath(entry.metadata, "--json");
    if (!writable) return reportError(writable.error());
  }
  if (!options.depfile.empty()) {
    const Status writable = checkOutputPath(options.depfile, "-MF");
    if (!writable) return reportError(writable.error());
  }

  // Generate everything before writing anything, so a failing entry leaves
  // every output as it was.
  std::vector<Emitted> emitted;
  std::vector<std::string> allTemplates;
  Progress progress("emit", "outputs", static_cast<std::int64_t>(entries.size()), 1.0);
  for (const ManifestEntry& entry : entries) {
    const auto start = Clock::now();
    auto result = emitVariant(entry.request, source);
    if (!result) return reportError(result.error());
    if (options.timings) {
      std::fprintf(stderr, "noisegen: emit %s: %.3f ms\n", entry.output.c_str(),
                   std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
    for (const std::string& file : templateFiles(source, result->templates)) {
      if (std::find(allTemplates.begin(), allTemplates.end(), file) == allTemplates.end()) {
        allTemplates.push_back(file);
      }
    }
    emitted.push_back(std::move(*result));
    if (entries.size() > 1) progress.update(static_cast<std::int64_t>(emitted.size()));
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    Status status = writeOutput(entries[i].output, emitted[i].content);
    if (status && !entries[i].metadata.empty())
      status = writeOutput(entries[i].metadata, emitted[i].metadata);
    if (status && options.depfileNextToOutput && options.depfile.empty() &&
        entries[i].output != "-") {
      std::vector<std::string> dependencies = templateFiles(source, emitted[i].templates);
      dependencies.insert(dependencies.end(), extraDependencies.begin(), extraDependencies.end());
      status =
          writeOutput(entries[i].output + ".d", makeDepfile({entries[i].output}, dependencies));
    }
    if (!status) return reportError(status.error());
  }
  if (!options.depfile.empty()) {
    std::vector<std::string> targets;
    for (const ManifestEntry& entry : entries) targets.push_back(entry.output);
    std::vector<std::string> dependencies = allTemplates;
    dependencies.insert(dependencies.end(), extraDependencies.begin(), extraDependencies.end());
    const Status status = writeOutput(options.depfile, makeDepfile(targets, dependencies));
    if (!status) return reportError(status.error());
  }
  return 0;
}

}  // namespace

void registerEmit(CLI::App& app, Action& action) {
  auto options = std::make_shared<EmitOptions>();
  CLI::App* command = app.add_subcommand(
      "emit", "Emit GLSL, SPIR-V or a C header for a variant (or a manifest of variants)");
  addVariantOptions(*command, options->variant);
  command
      ->add_option("--as", options->as,
                   "shader (a compute shader filling a buffer) or library (includable "
                   "functions such as float ng_noise3(vec3))")
      ->capture_default_str();
  command->add_option("--prefix", options->prefix, "Library function prefix")
      ->capture_default_str();
  command->add_option(
      "--format", options->format,
      "glsl, spirv or c-header (default: from -o's extension .glsl/.comp, .spv, .h)");
  command->add_option("-o,--output", options->output, "Output file, or - for stdout");
  command->add_option("--name", options->name,
                      "C header array name (default ng_<variant with _ for ->)");
  command
      ->add_option("--target-env", options->targetEnv,
                   "vulkan1.0, vulkan1.1, vulkan1.2 or vulkan1.3")
      ->capture_default_str();
  command->add_flag("-O,--optimize", options->optimize, "Run the SPIRV-Tools optimizer in-process");
  command->add_flag("--MD", options->depfileNextToOutput, "Write a make-syntax depfile OUT.d");
  command->add_option("--MF", options->depfile, "Write the depfile to this path");
  command->add_option("--json", options->json, "Write binding metadata (JSON) to this path");
  command->add_option("--template-dir", options->templateDir,
                      "Read templates from DIR/templates instead of the embedded copies "
                      "(so depfiles can list them)");
  command->add_option("--manifest", options->manifest,
                      "JSON manifest of many outputs (docs/build-integration.md)");
  command
      ->add_option("--tables-set", options->tablesSet,
                   "Descriptor set of the tables uniform buffer")
      ->capture_default_str();
  command
      ->add_option("--table-layout", options->tableLayout,
                   "Split table: gems (2D permutation texture + combined permutation-gradient "
                   "table) or plain (permutation + gradient tables)")
      ->capture_default_str();
  command->add_option(
      "--tables-binding", options->tablesBinding,
      "Binding of the tables uniform buffer (default: 1 for shader, 0 for library)");
  command
      ->add_option("--render-form", options->renderForm,
                   "--as shader: runs (16 pixels per invocation, rows padded, lavapipe's form) or "
                   "gpu (templates/main/render_gpu.comp, the form GPUs render with)")
      ->capture_default_str();
  command->add_flag("--timings", options->timings, "Print the time each output took to emit");
  command->callback([options, &action] { action = [options] { return runEmit(*options); }; });
}

}  // namespace noisegen::cli
