#include "cli/eval_command.h"

#include <cstdio>
#include <iostream>

#include "run/eval_job.h"

namespace noisegen::cli {
namespace {

int runEval(const Fields& fields) {
  auto request = evalRequestFromFields(fields);
  if (!request) return reportError(request.error());
  // Everything is computed before anything is printed: a failure prints nothing.
  auto result = evaluatePoints(*request, std::cin);
  if (!result) return reportError(result.error());
  // One line per point: the value, or R G B, or the value then its gradient.
  const auto channels = static_cast<std::size_t>(result->channels);
  for (std::size_t i = 0; i < result->values.size(); ++i) {
    std::printf(i % channels + 1 == channels ? "%.9g\n" : "%.9g ", result->values[i]);
  }
  return 0;  // main() reports a failed write to stdout
}

}  // namespace

void registerEval(CLI::App& app, Action& action) {
  registerFieldCommand(
      app, action, Command::eval,
      "Noise values at points (one per line, dim numbers separated by spaces or commas)", runEval);
}

}  // namespace noisegen::cli
