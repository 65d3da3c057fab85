#include "cli/analyze_command.h"

#include <csignal>
#include <cstdio>
#include <memory>
#include <vector>

#include "analyze/analysis.h"
#include "analyze/hash_report.h"
#include "analyze/hash_stream.h"
#include "analyze/report.h"
#include "analyze/report_image.h"
#include "cli/split_options.h"
#include "io/atomic_file.h"
#include "io/image_writer.h"
#include "variant/registry.h"
#include "vk/context.h"

namespace noisegen::cli {
namespace {

constexpr int kMinSide = 16;
constexpr int kMaxSide = 4096;
constexpr int kMaxSlices = 64;
constexpr std::int64_t kMaxSamples = std::int64_t{1} << 26;
constexpr std::int64_t kMaxWords = std::int64_t{1} << 28;  // 1 GiB of stream in a file

struct AnalyzeOptions {
  VariantOptions variant;
  SplitCliOptions split;
  std::string size = "2048x2048";
  int slices = 4;
  std::string scale = "0.0625";
  std::string origin = "0,0,0.5,0.5";
  std::string cutoff = "1";
  int bins = 60;
  int maxPeriod = 1024;
  std::string json;
  std::string png;
  std::string device;
  bool hashes = false;
  std::string hashStream;
  std::int64_t words = 0;
  std::string output;
};

Status checkRange(const std::string& option, std::int64_t value, std::int64_t low,
                  std::int64_t high) {
  if (value >= low && value <= high) return okStatus();
  return usageError(option + " " + std::to_string(value) + ": must be " + std::to_string(low) +
                    " to " + std::to_string(high));
}

Result<analyze::SampleOptions> resolveSample(const AnalyzeOptions& o) {
  analyze::SampleOptions s;
  auto size = parseSize(o.size, "--size", kMaxSide);
  if (!size) return size.error();
  if (size->x < kMinSide || size->y < kMinSide)
    return usageError("--size " + o.size + ": each side must be 16 to 4096");
  NG_TRY(checkRange("--slices", o.slices, 1, kMaxSlices));
  if (std::int64_t{o.slices} * size->x * size->y > kMaxSamples) {
    return usageError("--slices " + std::to_string(o.slices) +
                      ": slices x width x height must be at most 67108864");
  }
  NG_TRY(checkRange("--max-period", o.maxPeriod, 16, 4096));
  auto scale = parseFinite(o.scale, "--scale", true);
  if (!scale) return scale.error();
  if (*scale > 1.0)
    return usageError("--scale " + o.scale + ": must be greater than 0 and at most 1");
  auto origin = parseVector(o.origin, "--origin");
  if (!origin) return origin.error();
  for (int axis = 0; axis < 4; ++axis) {
    if (std::abs((*origin)[axis]) > 1e6)
      return usageError("--origin '" + o.origin + "': each component must be within +-1e6");
  }
  s.width = size->x;
  s.height = size->y;
  s.slices = o.slices;
  s.scale = *scale;
  s.origin = *origin;
  s.maxPeriod = o.maxPeriod;
  return s;
}

Result<analyze::AnalyzeRequest> resolveRequest(const AnalyzeOptions& o) {
  analyze::AnalyzeRequest request;
  auto variant = resolveVariant(o.variant);
  if (!variant) return variant.error();
  auto sample = resolveSample(o);
  if (!sample) return sample.error();
  auto split = resolveSplitOptions(o.split);
  if (!split) return split.error();
  auto cutoff = parseFinite(o.cutoff, "--cutoff", true);
  if (!cutoff) return cutoff.error();
  const double nyquist = 0.5 / sample->scale;
  if (*cutoff > nyquist) {
    return usageError("--cutoff " + o.cutoff + ": must be greater than 0 and at most " +
                      std::to_string(nyquist) + " (the Nyquist frequency, 0.5 / --scale)");
  }
  NG_TRY(checkRange("--bins", o.bins, 4, 1000));
  request.variant = *variant;
  request.sample = *sample;
  request.split = *split;
  request.cutoff = *cutoff;
  request.histogram.bins = o.bins;
  return request;
}

// The files -o, --json and --png name: checked before any work.
Status checkOutputs(const AnalyzeOptions& o) {
  if (!o.json.empty()) NG_TRY(checkOutputPath(o.json, "--json"));
  if (!o.png.empty()) {
    if (io::formatFromPath(o.png) != io::ImageFormat::png)
      return usageError("--png '" + o.png + "': the report is a .png file");
    NG_TRY(checkOutputPath(o.png, "--png"));
  }
  return okStatus();
}

Status writePng(const std::string& path, const analyze::Analysis& analysis) {
  const analyze::ReportImage image = analyze::reportImage(analysis);
  auto writer = io::openImageWriter(path, {image.width, image.height, {"Y"}});
  if (!writer) return writer.error();
  NG_TRY((*writer)->writeRows(0, image.height, image.pixels.data()));
  return (*writer)->finish();
}

// --json FILE (or - for stdout instead of the table) and the table.
Status writeText(const std::string& json, const std::string& jsonText, const std::string& table) {
  if (json == "-") {
    std::fputs(jsonText.c_str(), stdout);
    return okStatus();
  }
  if (!json.empty()) NG_TRY(io::writeFileAtomically(json, jsonText));
  std::fputs(table.c_str(), stdout);
  return okStatus();
}

int runVariant(const AnalyzeOptions& o) {
  auto request = resolveRequest(o);
  if (!request) return reportError(request.error());
  if (Status outputs = checkOutputs(o); !outputs) return reportError(outputs.error());
  auto context = vk::Context::create({o.device, false});
  if (!context) return reportError(context.error());
  auto analysis = analyze::analyzeVariant(**context, *request);
  if (!analysis) return reportError(analysis.error());
  if (!o.png.empty()) {
    if (Status png = writePng(o.png, *analysis); !png) return reportError(png.error());
  }
  const Status text =
      writeText(o.json, analyze::analysisJson(*analysis), analyze::analysisTable(*analysis));
  return text ? 0 : reportError(text.error());
}

int runHashes(const AnalyzeOptions& o) {
  if (Status range = checkRange("--dim", o.variant.dim, kMinDim, kMaxDim); !range)
    return reportError(range.error());
  if (Status outputs = checkOutputs(o); !outputs) return reportError(outputs.error());
  std::vector<analyze::HashQuality> results;
  for (const HashInfo& hash : hashes())
    results.push_back(analyze::hashQuality(hash.value, {o.variant.dim, o.variant.seed}));
  const Status text =
      writeText(o.json, analyze::hashQualityJson(results), analyze::hashQualityTable(results));
  return text ? 0 : reportError(text.error());
}

Result<Hash> resolveStream(const AnalyzeOptions& o) {
  const auto hash = findHash(o.hashStream);
  if (!hash) {
    return usageError("--hash-stream '" + o.hashStream +
                      "': unknown hash (allowed: " + joinedHashNames() + ")");
  }
  NG_TRY(checkRange("--dim", o.variant.dim, kMinDim, kMaxDim));
  if (o.output.empty()) return usageError("--hash-stream needs -o FILE (or -o - for stdout)");
  if (o.output != "-") NG_TRY(checkRange("--words", o.words, 1, kMaxWords));
  if (o.output == "-") NG_TRY(checkRange("--words", o.words, 0, kMaxWords));
  NG_TRY(checkOutputPath(o.output, "-o"));
  return *hash;
}

// Raw 32-bit words in the machine's byte order (dieharder -g 200 reads them
// from stdin, -g 201 from a file); --words 0 streams until the reader stops.
int runHashStream(const AnalyzeOptions& o) {
  auto hash = resolveStream(o);
  if (!hash) return reportError(hash.error());
  std::unique_ptr<io::AtomicFile> file;
  if (o.output != "-") {
    auto created = io::AtomicFile::create(o.output);
    if (!created) return reportError(created.error());
    file = std::make_unique<io::AtomicFile>(std::move(*created));
  }
  std::signal(SIGPIPE, SIG_IGN);  // a reader that has read enough is not a failure
  std::FILE* out = file ? file->stream() : stdout;
  analyze::HashStream stream(*hash, o.variant.dim, o.variant.seed);
  std::vector<std::uint32_t> chunk(1 << 14);
  for (std::int64_t written = 0; o.words == 0 || written < o.words;) {
    const auto count = std::size_t(
        o.words == 0 ? std::int64_t(chunk.size())
                     : std::min<std::int64_t>(std::int64_t(chunk.size()), o.words - written));
    for (std::size_t i = 0; i < count; ++i) chunk[i] = stream.next();
    if (std::fwrite(chunk.data(), sizeof(std::uint32_t), count, out) != count) {
      if (!file) return 0;  // the reader closed the pipe
      return reportError(runtimeError("-o '" + o.output + "': write failed"));
    }
    written += std::int64_t(count);
  }
  if (file) {
    if (Status committed = file->commit(); !committed) return reportError(committed.error());
  } else if (std::fflush(stdout) != 0) {
    return 0;
  }
  return 0;
}

int runAnalyze(const AnalyzeOptions& o) {
  if (o.hashes && !o.hashStream.empty())
    return reportError(usageError("--hashes and --hash-stream: give one of them"));
  if (!o.output.empty() && o.hashStream.empty())
    return reportError(
        usageError("-o: only with --hash-stream (the report goes to --json, --png)"));
  if (o.hashes) return runHashes(o);
  if (!o.hashStream.empty()) return runHashStream(o);
  return runVariant(o);
}

void addSampleOptions(CLI::App& command, AnalyzeOptions& o) {
  command.add_option("--size", o.size, "Slice size WxH, each side 16 to 4096")
      ->capture_default_str();
  command.add_option("--slices", o.slices, "Slices to average, 1 to 64")->capture_default_str();
  command.add_option("--scale", o.scale, "Lattice units per pixel, (0, 1]")->capture_default_str();
  command.add_option("--origin", o.origin, "Position of slice 0's pixel (0,0): x,y[,z[,w]]")
      ->capture_default_str();
  command
      .add_option("--cutoff", o.cutoff,
                  "Report the energy above this frequency (cycles per lattice unit)")
      ->capture_default_str();
  command.add_option("--bins", o.bins, "Histogram bins over [-1.5, 1.5), 4 to 1000")
      ->capture_default_str();
  command
      .add_option("--max-period", o.maxPeriod, "Longest period searched, 16 to 4096 lattice units")
      ->capture_default_str();
}

}  // namespace

void registerAnalyze(CLI::App& app, Action& action) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* command = app.add_subcommand(
      "analyze", "Measure a variant's quality: spectrum, anisotropy, statistics, repetition");
  addVariantOptions(*command, o->variant);
  addSplitOptions(*command, o->split);
  addSampleOptions(*command, *o);
  command->add_option("--json", o->json,
                      "Write every number as JSON to FILE (- : stdout, no table)");
  command->add_option("--png", o->png, "Write the one-picture report (slice, spectra, histogram)");
  command->add_option("--device", o->device, "Vulkan device: index or name substring");
  command->add_flag("--hashes", o->hashes,
                    "Measure every hash instead: distinct values, digit bias, avalanche, corners");
  command->add_option("--hash-stream", o->hashStream,
                      "Write this hash's output stream over the lattice (for dieharder) to -o");
  command->add_option("--words", o->words, "32-bit words of --hash-stream (0 with -o -: endless)")
      ->capture_default_str();
  command->add_option("-o,--output", o->output, "File of --hash-stream, or - for stdout");
  command->callback([o, &action] { action = [o] { return runAnalyze(*o); }; });
}

}  // namespace noisegen::cli
