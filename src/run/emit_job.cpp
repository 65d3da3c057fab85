#include "run/emit_job.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>

#include "compile/outputs.h"
#include "io/atomic_file.h"
#include "io/output_paths.h"
#include "io/read_file.h"
#include "request/emit_request.h"
#include "run/limits.h"
#include "util/error_text.h"

namespace noisegen {
namespace {

using Clock = std::chrono::steady_clock;

// Every output, metadata file and depfile is its own file.
Status checkDistinct(const EmitJob& job) {
  std::vector<io::NamedOutput> outputs;
  for (const ManifestEntry& entry : job.entries) {
    outputs.push_back({entry.output, "output"});
    if (!entry.metadata.empty()) outputs.push_back({entry.metadata, "json"});
    if (job.depfilePerOutput && job.depfile.empty() && entry.output != "-") {
      outputs.push_back({entry.output + ".d", "md"});
    }
  }
  if (!job.depfile.empty()) outputs.push_back({job.depfile, "mf"});
  if (!job.manifest.empty()) outputs.push_back({job.manifest, "manifest"});
  return io::checkDistinctOutputs(outputs);
}

Status writeOutput(const std::string& path, const std::string& content, std::FILE* out) {
  if (path == "-") {
    // A failed write shows in the stream's error flag, which the caller
    // checks when it flushes (cli/main.cpp).
    std::fwrite(content.data(), 1, content.size(), out);
    return okStatus();
  }
  auto written = io::writeFileIfChanged(path, content);
  if (!written) return written.error();
  return okStatus();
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

// A depfile names every output and dependency; one it cannot write is
// refused before any work.
Status checkDepfileNames(const EmitJob& job) {
  if (!job.depfilePerOutput && job.depfile.empty()) return okStatus();
  const auto check = [](const std::string& path, const char* name) -> Status {
    if (canNameInDepfile(path)) return okStatus();
    return usageError(field(name) + " " + quoteToken(path) +
                      ": a depfile cannot name a path with a newline, carriage return or tab");
  };
  for (const ManifestEntry& entry : job.entries) NG_TRY(check(entry.output, "output"));
  if (!job.manifest.empty()) NG_TRY(check(job.manifest, "manifest"));
  if (job.templateDir) NG_TRY(check(job.templateDir->string(), "template-dir"));
  return okStatus();
}

}  // namespace

Result<EmitJob> emitJobFromFields(const Fields& fields) {
  EmitJob job;
  job.depfilePerOutput = fields.given("md");
  job.depfile = fields.text("mf");
  if (!job.depfile.empty()) NG_TRY(io::checkOutputPath(job.depfile, "mf"));
  if (fields.given("template-dir")) {
    const std::filesystem::path dir = fields.text("template-dir");
    std::error_code error;
    if (!std::filesystem::is_directory(dir / "templates", error)) {
      return usageError(field("template-dir") + " " + quoteToken(dir.string()) +
                        ": no templates/ folder in it");
    }
    job.templateDir = dir;
  }
  if (fields.given("manifest")) {
    NG_TRY(checkManifestAlone(fields, [](const FieldInfo& info) { return info.inManifest; }));
    job.manifest = fields.text("manifest");
    auto text = io::readBoundedFile(job.manifest, kMaxManifestBytes, "manifest");
    if (!text) return text.error();
    auto entries = parseManifest(*text, job.manifest);
    if (!entries) return entries.error();
    job.entries = std::move(*entries);
  } else {
    auto entry = emitEntryFromFields(fields);
    if (!entry) return entry.error();
    job.entries.push_back(std::move(*entry));
  }
  NG_TRY(checkDistinct(job));
  NG_TRY(checkDepfileNames(job));
  return job;
}

Result<std::vector<EmitTiming>> runEmitJob(const EmitJob& job, std::FILE* standardOutput,
                                           const EmitProgress& progress) {
  const TemplateSource source =
      job.templateDir ? TemplateSource::directory(*job.templateDir) : TemplateSource::embedded();
  std::vector<std::string> extraDependencies;
  if (!job.manifest.empty()) extraDependencies.push_back(job.manifest);
  // Generate everything before writing anything.
  std::vector<Emitted> emitted;
  std::vector<EmitTiming> timings;
  std::vector<std::string> allTemplates;
  for (const ManifestEntry& entry : job.entries) {
    const auto start = Clock::now();
    auto result = emitVariant(entry.request, source);
    if (!result) return result.error();
    timings.push_back(
        {entry.output, std::chrono::duration<double, std::milli>(Clock::now() - start).count()});
    for (const std::string& file : templateFiles(source, result->templates)) {
      if (std::find(allTemplates.begin(), allTemplates.end(), file) == allTemplates.end()) {
        allTemplates.push_back(file);
      }
    }
    emitted.push_back(std::move(*result));
    if (progress) progress(static_cast<int>(emitted.size()), static_cast<int>(job.entries.size()));
  }
  // Every file or none: outputs, metadata and depfiles are renamed together.
  io::OutputTransaction transaction;
  for (std::size_t i = 0; i < job.entries.size(); ++i) {
    const ManifestEntry& entry = job.entries[i];
    NG_TRY(writeOutput(entry.output, emitted[i].content, standardOutput));
    if (!entry.metadata.empty()) {
      NG_TRY(writeOutput(entry.metadata, emitted[i].metadata, standardOutput));
    }
    if (job.depfilePerOutput && job.depfile.empty() && entry.output != "-") {
      std::vector<std::string> dependencies = templateFiles(source, emitted[i].templates);
      dependencies.insert(dependencies.end(), extraDependencies.begin(), extraDependencies.end());
      NG_TRY(writeOutput(entry.output + ".d", makeDepfile({entry.output}, dependencies),
                         standardOutput));
    }
  }
  if (!job.depfile.empty()) {
    std::vector<std::string> targets;
    for (const ManifestEntry& entry : job.entries) targets.push_back(entry.output);
    std::vector<std::string> dependencies = allTemplates;
    dependencies.insert(dependencies.end(), extraDependencies.begin(), extraDependencies.end());
    NG_TRY(writeOutput(job.depfile, makeDepfile(targets, dependencies), standardOutput));
  }
  NG_TRY(transaction.publish());
  return timings;
}

}  // namespace noisegen
