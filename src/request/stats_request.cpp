#include "request/stats_request.h"

#include <filesystem>
#include <vector>

#include "io/output_paths.h"
#include "request/bench_request.h"
#include "util/error_text.h"
#include "vk/null_device.h"

namespace noisegen {
namespace {

// The disasm field: a folder, or a new one in an existing folder.
Status checkDisasmFolder(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return okStatus();
  std::error_code error;
  const fs::path folder(path);
  if (fs::exists(folder, error) && !fs::is_directory(folder, error))
    return usageError(field("disasm") + " " + quoteToken(path) + ": exists and is not a folder");
  const fs::path parent = folder.has_parent_path() ? folder.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, error)) {
    return usageError(field("disasm") + " " + quoteToken(path) + ": folder '" + parent.string() +
                      "' does not exist");
  }
  return okStatus();
}

}  // namespace

Result<StatsJob> statsRequestFromFields(const Fields& fields) {
  StatsJob job;
  stats::StatsRequest& request = job.stats;
  for (const std::string& name : fields.all("form")) {
    const auto form = stats::findForm(name);
    if (!form) {
      return usageError(field("form") + " " + quoteToken(name) +
                        ": unknown form (allowed: " + stats::joinedFormNames() + ")");
    }
    request.forms.push_back(*form);
  }
  for (const std::string& name : fields.all("family")) {
    if (name == "all") {
      for (const vk::GpuFamily& family : vk::nullDeviceFamilies())
        request.families.emplace_back(family.name);
      continue;
    }
    if (vk::findNullDeviceFamily(name) == nullptr) {
      return usageError(field("family") + " " + quoteToken(name) +
                        ": unknown GPU family (allowed: all, " + vk::joinedNullDeviceFamilyNames() +
                        ")");
    }
    request.families.push_back(name);
  }
  request.compile.optimize = fields.given("optimize");
  job.json = fields.text("json");
  job.csv = fields.text("csv");
  job.disasm = fields.text("disasm");
  request.keepDisassembly = !job.disasm.empty();
  std::vector<io::NamedOutput> outputs;
  for (const auto& [path, name] : {std::pair{job.json, "json"}, {job.csv, "csv"}}) {
    if (path.empty()) continue;
    NG_TRY(io::checkOutputPath(path, name));
    outputs.push_back({path, name});
  }
  NG_TRY(io::checkDistinctOutputs(outputs));
  NG_TRY(checkDisasmFolder(job.disasm));
  auto variants = matrixVariantsFromFields(fields);
  if (!variants) return variants.error();
  request.variants = std::move(*variants);
  auto custom = customFromFields(fields);
  if (!custom) return custom.error();
  request.custom = std::move(*custom);
  return job;
}

}  // namespace noisegen
