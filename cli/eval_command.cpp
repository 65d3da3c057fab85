#include "cli/eval_command.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/split_options.h"
#include "io/points.h"
#include "ref/reference.h"
#include "ref/shaped.h"
#include "run/evaluator.h"
#include "vk/context.h"

namespace noisegen::cli {
namespace {

struct EvalOptions {
  VariantOptions variant;
  SplitCliOptions split;
  std::string input = "-";
  std::string backend = "vulkan";
  std::string device;
};

// outputChannels(variant) values per point.
Result<std::vector<double>> evaluate(const EvalOptions& options, const Variant& variant,
                                     const std::vector<glm::dvec4>& points) {
  std::vector<ref::LatticePoint> split;
  split.reserve(points.size());
  for (const glm::dvec4& p : points) split.push_back(ref::splitPoint(p));
  std::vector<double> values;
  values.reserve(points.size());
  if (options.backend == "cpu") {
    for (const auto& point : split) {
      const ref::Sample sample = ref::sample(variant, point);
      values.insert(values.end(), sample.channels.begin(), sample.channels.begin() + sample.count);
    }
    return values;
  }
  auto context = vk::Context::create({options.device, false});
  if (!context) return context.error();
  auto splitOptions = resolveSplitOptions(options.split);
  if (!splitOptions) return splitOptions.error();
  auto evaluator = Evaluator::create(**context, variant, ShaderForm::evaluator, *splitOptions);
  if (!evaluator) return evaluator.error();
  auto gpu = evaluator->evaluate(split);
  if (!gpu) return gpu.error();
  for (float value : *gpu) values.push_back(value);
  return values;
}

int runEval(const EvalOptions& options) {
  auto variant = resolveVariant(options.variant);
  if (!variant) return reportError(variant.error());
  if (auto splitOptions = resolveSplitOptions(options.split); !splitOptions) {
    return reportError(splitOptions.error());
  }
  Result<std::vector<glm::dvec4>> points = std::vector<glm::dvec4>{};
  if (options.input == "-") {
    points = io::parsePoints(std::cin, variant->dim, "stdin");
  } else {
    std::ifstream in(options.input);
    if (!in) return reportError(usageError("--input '" + options.input + "': cannot open file"));
    points = io::parsePoints(in, variant->dim, options.input);
  }
  if (!points) return reportError(points.error());
  // Everything is computed before anything is printed: a failure prints nothing.
  auto values = evaluate(options, *variant, *points);
  if (!values) return reportError(values.error());
  // One line per point: the value, or R G B, or the value then its gradient.
  const auto channels = static_cast<std::size_t>(outputChannels(variant->shaping, variant->dim));
  for (std::size_t i = 0; i < values->size(); ++i) {
    std::printf(i % channels + 1 == channels ? "%.9g\n" : "%.9g ", (*values)[i]);
  }
  return 0;
}

}  // namespace

void registerEval(CLI::App& app, Action& action) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* command = app.add_subcommand(
      "eval", "Noise values at points (one per line, dim numbers separated by spaces or commas)");
  addVariantOptions(*command, options->variant);
  addSplitOptions(*command, options->split);
  command->add_option("-i,--input", options->input, "Points file, or - for stdin")
      ->capture_default_str();
  command->add_option("--backend", options->backend, "cpu (double-precision reference) or vulkan")
      ->check(CLI::IsMember({"cpu", "vulkan"}))
      ->capture_default_str();
  command->add_option("--device", options->device,
                      "Vulkan device: index or name substring (default: lavapipe when present)");
  command->callback([options, &action] { action = [options] { return runEval(*options); }; });
}

}  // namespace noisegen::cli
