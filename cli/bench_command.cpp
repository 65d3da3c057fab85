#include "cli/bench_command.h"

namespace noisegen::cli {

void registerBench(CLI::App& app, Action& action) {
  CLI::App* command = app.add_subcommand("bench", "Time variants on the chosen device (not yet built)");
  command->callback([&action] {
    action = [] { return reportError(usageError("bench: not implemented yet")); };
  });
}

}  // namespace noisegen::cli
