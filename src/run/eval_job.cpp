#include "run/eval_job.h"

#include <fstream>

#include "io/points.h"
#include "ref/shaped.h"
#include "run/evaluator.h"
#include "util/error_text.h"
#include "vk/context.h"

namespace noisegen {
namespace {

Result<std::vector<glm::dvec4>> readPoints(const EvalRequest& request,
                                           std::istream& standardInput) {
  const int dim = request.variant.dim;
  if (request.input == "-") return io::parsePoints(standardInput, dim, "stdin");
  std::ifstream in(request.input);
  if (!in)
    return usageError(field("input") + " " + quoteToken(request.input) + ": cannot open file");
  return io::parsePoints(in, dim, request.input);
}

}  // namespace

Result<EvalResult> evaluatePoints(const EvalRequest& request, std::istream& standardInput) {
  auto points = readPoints(request, standardInput);
  if (!points) return points.error();
  std::vector<ref::LatticePoint> split;
  split.reserve(points->size());
  for (const glm::dvec4& p : *points) split.push_back(ref::splitPoint(p));
  EvalResult out;
  out.channels = outputChannels(request.variant.shaping, request.variant.dim);
  out.values.reserve(split.size() * static_cast<std::size_t>(out.channels));
  if (request.backend == EvalBackend::cpu) {
    for (const auto& point : split) {
      const ref::Sample sample = ref::sample(request.variant, point);
      out.values.insert(out.values.end(), sample.channels.begin(),
                        sample.channels.begin() + sample.count);
    }
    return out;
  }
  auto context = vk::Context::create({request.device, false});
  if (!context) return context.error();
  auto evaluator =
      Evaluator::create(**context, request.variant, ShaderForm::evaluator, request.split);
  if (!evaluator) return evaluator.error();
  auto gpu = evaluator->evaluate(split);
  if (!gpu) return gpu.error();
  for (float value : *gpu) out.values.push_back(value);
  return out;
}

}  // namespace noisegen
