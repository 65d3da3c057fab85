#include "analyze/analyze_job.h"

#include <cerrno>
#include <cstdio>
#include <memory>
#include <vector>

#include "analyze/hash_report.h"
#include "analyze/hash_stream.h"
#include "analyze/report.h"
#include "analyze/report_image.h"
#include "io/atomic_file.h"
#include "io/image_writer.h"
#include "variant/registry.h"
#include "vk/context.h"

namespace noisegen::analyze {
namespace {

Status writePng(const std::string& path, const Analysis& analysis) {
  const ReportImage image = reportImage(analysis);
  auto writer = io::openImageWriter(path, {image.width, image.height, {"Y"}});
  if (!writer) return writer.error();
  NG_TRY((*writer)->writeRows(0, image.height, image.pixels.data()));
  return (*writer)->finish();
}

// The JSON goes to --json's file (the table to stdout), or with --json - to
// stdout instead of the table.
Result<std::string> textFor(const std::string& json, const std::string& jsonText,
                            const std::string& table) {
  if (json == "-") return jsonText;
  if (!json.empty()) NG_TRY(io::writeFileAtomically(json, jsonText));
  return table;
}

Result<std::string> analyzeOne(const AnalyzeRunRequest& request) {
  auto context = vk::Context::create({request.device, false});
  if (!context) return context.error();
  auto analysis = analyzeVariant(**context, request.analysis);
  if (!analysis) return analysis.error();
  io::OutputTransaction transaction;  // the report image and the JSON, both or neither
  if (!request.png.empty()) NG_TRY(writePng(request.png, *analysis));
  auto text = textFor(request.json, analysisJson(*analysis), analysisTable(*analysis));
  if (!text) return text.error();
  NG_TRY(transaction.publish());
  return text;
}

Result<std::string> measureHashes(const AnalyzeRunRequest& request) {
  std::vector<HashQuality> results;
  for (const HashInfo& hash : hashes()) {
    results.push_back(hashQuality(hash.value, {request.dim, request.seed}));
  }
  return textFor(request.json, hashQualityJson(results), hashQualityTable(results));
}

// Raw 32-bit words in the machine's byte order (dieharder -g 200 reads them
// from stdin, -g 201 from a file).
Result<std::string> writeHashStream(const AnalyzeRunRequest& request, std::FILE* standardOutput) {
  std::unique_ptr<io::AtomicFile> file;
  if (request.output != "-") {
    auto created = io::AtomicFile::create(request.output);
    if (!created) return created.error();
    file = std::make_unique<io::AtomicFile>(std::move(*created));
  }
  std::FILE* out = file ? file->stream() : standardOutput;
  HashStream stream(request.hash, request.dim, request.seed);
  std::vector<std::uint32_t> chunk(1 << 14);
  for (std::int64_t written = 0; request.words == 0 || written < request.words;) {
    const auto count = static_cast<std::size_t>(
        request.words == 0
            ? std::int64_t(chunk.size())
            : std::min<std::int64_t>(std::int64_t(chunk.size()), request.words - written));
    for (std::size_t i = 0; i < count; ++i) chunk[i] = stream.next();
    if (std::fwrite(chunk.data(), sizeof(std::uint32_t), count, out) != count) {
      // An endless stream ends when its reader closes the pipe (EPIPE where
      // SIGPIPE is ignored); that is its normal end, not an error to report.
      if (!file && request.words == 0 && errno == EPIPE) {
        std::clearerr(out);
        return std::string();
      }
      return runtimeError(field("output") + " '" + request.output + "': write failed");
    }
    written += std::int64_t(count);
  }
  if (file) NG_TRY(file->commit());
  if (!file && std::fflush(standardOutput) != 0 && request.words != 0) {
    return runtimeError("cannot write to standard output");
  }
  return std::string();
}

}  // namespace

Result<std::string> runAnalyzeJob(const AnalyzeRunRequest& request, std::FILE* standardOutput) {
  switch (request.mode) {
    case AnalyzeMode::hashes:
      return measureHashes(request);
    case AnalyzeMode::hashStream:
      return writeHashStream(request, standardOutput);
    case AnalyzeMode::variant:
      break;
  }
  return analyzeOne(request);
}

}  // namespace noisegen::analyze
