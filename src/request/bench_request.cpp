#include "request/bench_request.h"

#include <fstream>
#include <sstream>

#include "bench/matrix.h"
#include "io/output_paths.h"
#include "io/read_file.h"
#include "request/numbers.h"
#include "request/render_request.h"
#include "run/limits.h"
#include "run/render_form.h"

namespace noisegen {

Result<std::vector<Variant>> matrixVariantsFromFields(const Fields& fields) {
  std::vector<Variant> out;
  for (const std::string& name : fields.all("spec")) {
    auto variant = parseVariant(name);
    if (!variant) return variant.error();
    out.push_back(*variant);
  }
  if (fields.given("matrix")) {
    auto listed = bench::readMatrixFile(fields.text("matrix"));
    if (!listed) return listed.error();
    out.insert(out.end(), listed->begin(), listed->end());
  }
  if (out.empty()) out = bench::defaultMatrix();
  return out;
}

Result<std::optional<bench::CustomFunction>> customFromFields(const Fields& fields) {
  if (!fields.given("custom")) {
    for (std::string_view name : {"entry", "dim"}) {
      if (fields.given(name)) {
        return usageError(field(name) + ": only meaningful with " + field("custom"));
      }
    }
    return std::optional<bench::CustomFunction>();
  }
  const std::string path = fields.text("custom");
  if (!fields.given("entry")) {
    return usageError(field("custom") + " " + quoteToken(path) + ": " + field("entry") +
                      " NAME names the function");
  }
  auto dim = parseInteger(fields.text("dim"), "dim", 1, 4);
  if (!dim) return dim.error();
  auto text = io::readBoundedFile(path, kMaxCustomBytes, "custom");
  if (!text) return text.error();
  bench::CustomFunction function{*text, path, fields.text("entry"), static_cast<int>(*dim)};
  // A bad entry or dimension fails here, before the device opens.
  if (auto glsl = bench::generateCustomGlsl(function); !glsl) return glsl.error();
  return std::optional<bench::CustomFunction>(std::move(function));
}

Result<BenchRequest> benchRequestFromFields(const Fields& fields) {
  BenchRequest request;
  auto size = parseSize(fields.text("size"), "size", kMaxBenchSide);
  if (!size) return size.error();
  request.options.width = size->x;
  request.options.height = size->y;
  auto repeat = parseInteger(fields.text("repeat"), "repeat", 1, kMaxBenchRepeat);
  if (!repeat) return repeat.error();
  request.options.repeat = static_cast<int>(*repeat);
  auto warmup = parseInteger(fields.text("warmup"), "warmup", 0, kMaxBenchRepeat);
  if (!warmup) return warmup.error();
  request.options.warmup = static_cast<int>(*warmup);
  request.options.compile.optimize = fields.given("optimize");
  request.options.interleave = fields.given("interleave");
  auto form = renderFormFromFields(fields);
  if (!form) return form.error();
  request.options.renderForm = *form;
  request.json = fields.text("json");
  request.csv = fields.text("csv");
  std::vector<io::NamedOutput> outputs;
  for (const auto& [path, name] : {std::pair{request.json, "json"}, {request.csv, "csv"}}) {
    if (path.empty()) continue;
    NG_TRY(io::checkOutputPath(path, name));
    outputs.push_back({path, name});
  }
  NG_TRY(io::checkDistinctOutputs(outputs));
  auto variants = matrixVariantsFromFields(fields);
  if (!variants) return variants.error();
  request.variants = std::move(*variants);
  auto custom = customFromFields(fields);
  if (!custom) return custom.error();
  request.custom = std::move(*custom);
  request.cpuPeers = fields.given("cpu-peers");
  request.device = fields.text("device");
  return request;
}

}  // namespace noisegen
