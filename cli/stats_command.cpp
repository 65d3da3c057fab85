#include "cli/stats_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/matrix_options.h"
#include "cli/progress.h"
#include "io/atomic_file.h"
#include "stats/collect.h"
#include "stats/report.h"
#include "vk/null_device.h"

namespace noisegen::cli {
namespace {

struct StatsCommandOptions {
  MatrixCliOptions matrix;  // --spec, --matrix, --custom, --entry, --dim
  std::vector<std::string> forms;
  std::vector<std::string> families;
  std::string json;
  std::string csv;
  std::string disasm;
  bool optimize = false;
};

// --disasm DIR: a folder, or a new one in an existing folder (made at the end).
Status checkDisasmFolder(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return okStatus();
  std::error_code error;
  const fs::path folder(path);
  if (fs::exists(folder, error) && !fs::is_directory(folder, error))
    return usageError("--disasm '" + path + "': exists and is not a folder");
  const fs::path parent = folder.has_parent_path() ? folder.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, error))
    return usageError("--disasm '" + path + "': folder '" + parent.string() + "' does not exist");
  return okStatus();
}

Result<stats::StatsRequest> resolveRequest(const StatsCommandOptions& options) {
  stats::StatsRequest request;
  auto variants = resolveMatrix(options.matrix);
  if (!variants) return variants.error();
  request.variants = std::move(*variants);
  auto custom = resolveCustom(options.matrix);
  if (!custom) return custom.error();
  request.custom = std::move(*custom);
  for (const std::string& name : options.forms) {
    const auto form = stats::findForm(name);
    if (!form) {
      return usageError("--form '" + name +
                        "': unknown form (allowed: " + stats::joinedFormNames() + ")");
    }
    request.forms.push_back(*form);
  }
  for (const std::string& name : options.families) {
    if (vk::findNullDeviceFamily(name) == nullptr) {
      return usageError("--family '" + name + "': unknown GPU family (allowed: " +
                        vk::joinedNullDeviceFamilyNames() + ")");
    }
  }
  request.families = options.families;
  request.compile = {TargetEnv::vulkan1_0, options.optimize};
  request.keepDisassembly = !options.disasm.empty();
  if (!options.json.empty()) NG_TRY(checkOutputPath(options.json, "--json"));
  if (!options.csv.empty()) NG_TRY(checkOutputPath(options.csv, "--csv"));
  NG_TRY(checkDisasmFolder(options.disasm));
  return request;
}

Status writeOutputs(const stats::StatsReport& report, const StatsCommandOptions& options) {
  if (!options.json.empty()) NG_TRY(io::writeFileAtomically(options.json, stats::toJson(report)));
  if (!options.csv.empty()) NG_TRY(io::writeFileAtomically(options.csv, stats::toCsv(report)));
  if (!options.disasm.empty()) {
    std::error_code error;
    std::filesystem::create_directory(options.disasm, error);
    if (error) return runtimeError("--disasm '" + options.disasm + "': " + error.message());
    NG_TRY(stats::writeDisassembly(report, options.disasm));
  }
  return okStatus();
}

int runStats(const StatsCommandOptions& options) {
  auto request = resolveRequest(options);
  if (!request) return reportError(request.error());
  std::unique_ptr<Progress> shown;
  request->progress = [&shown](int done, int total, const std::string& what) {
    if (!shown) shown = std::make_unique<Progress>("stats", "pipelines", total, 1.0);
    shown->update(done, what);
  };
  auto report = stats::collectStatistics(*request);
  if (shown) shown->clear();
  if (!report) return reportError(report.error());
  const Status written = writeOutputs(*report, options);
  if (!written) return reportError(written.error());
  std::fputs(stats::formatTable(*report).c_str(), stdout);
  return 0;
}

}  // namespace

void registerStats(CLI::App& app, Action& action) {
  auto options = std::make_shared<StatsCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "stats",
      "Compiler statistics of variants on AMD GPUs, without a GPU: RADV's null hardware compiles "
      "each shader for a GPU family and reports instructions, registers, occupancy, memory reads "
      "and cycle estimates (not timings)");
  addMatrixOptions(*command, options->matrix, "measure");
  command->add_option("--form", options->forms,
                      "Shader form: render (16 pixels per invocation), gpu (one pixel per "
                      "invocation) or library (the function called once); repeatable "
                      "(default: all three)");
  command->add_option("--family", options->families,
                      "AMD GPU family to compile for (RADV_FORCE_FAMILY), e.g. vega10, navi21, "
                      "gfx1100; repeatable (default: vega10, navi21, gfx1100; `noisegen list "
                      "families` lists them)");
  command->add_option("--json", options->json, "Write the results as JSON");
  command->add_option("--csv", options->csv, "Write the results as CSV");
  command->add_option("--disasm", options->disasm,
                      "Write each pipeline's disassembly to DIR/<variant>.<form>.<family>.s");
  command->add_flag("-O,--optimize", options->optimize, "Run the SPIRV-Tools optimizer first");
  command->callback([options, &action] { action = [options] { return runStats(*options); }; });
}

}  // namespace noisegen::cli
