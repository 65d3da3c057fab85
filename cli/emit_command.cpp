#include "cli/emit_command.h"

namespace noisegen::cli {

void registerEmit(CLI::App& app, Action& action) {
  CLI::App* command = app.add_subcommand("emit", "Emit GLSL, SPIR-V or a C header for a variant");
  command->callback([&action] {
    action = [] { return reportError(usageError("emit: not implemented yet")); };
  });
}

}  // namespace noisegen::cli
