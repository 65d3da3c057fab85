// noisegen: a thin executable over noisegen::core. Each subcommand lives in
// its own file; this file parses and maps CLI11's errors to one-line messages
// with exit status 2.
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/bake_command.h"
#include "cli/bench_command.h"
#include "cli/common.h"
#include "cli/compare_command.h"
#include "cli/emit_command.h"
#include "cli/eval_command.h"
#include "cli/list_command.h"
#include "cli/render_command.h"
#include "cli/stats_command.h"

int main(int argc, char** argv) {
  using namespace noisegen::cli;
  CLI::App app("noisegen: specialized GLSL/SPIR-V noise, rendered on Vulkan", "noisegen");
  app.set_version_flag("--version", "noisegen " NOISEGEN_VERSION);
  app.require_subcommand(1);
  Action action;
  registerRender(app, action);
  registerList(app, action);
  registerEval(app, action);
  registerCompare(app, action);
  registerEmit(app, action);
  registerBench(app, action);
  registerBake(app, action);
  registerStats(app, action);
  // CLI11 reports an unknown command word only as "A subcommand is required".
  const CLI::App& commands = app;
  std::string known;
  bool found = false;
  for (const CLI::App* command : commands.get_subcommands([](const CLI::App*) { return true; })) {
    known += (known.empty() ? "" : ", ") + command->get_name();
    found |= argc > 1 && command->get_name() == argv[1];
  }
  if (argc > 1 && argv[1][0] != '-' && !found) {
    std::fprintf(stderr, "noisegen: error: unknown command '%s' (commands: %s)\n", argv[1],
                 known.c_str());
    return kExitUsage;
  }
  // glslc's -MD / -MF spellings; CLI11 allows one-letter single-dash names only.
  std::vector<std::string> arguments;
  for (int i = argc - 1; i >= 1; --i) {
    const std::string argument = argv[i];
    arguments.push_back(argument == "-MD" || argument == "-MF" ? "-" + argument : argument);
  }
  try {
    app.parse(arguments);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "noisegen: error: %s\n", e.what());
    return kExitUsage;
  }
  return action ? action() : kExitUsage;
}
