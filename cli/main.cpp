// noisegen: a thin executable over noisegen::core. Each subcommand lives in
// its own file; this file parses and maps CLI11's errors to one-line messages
// with exit status 2.
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/analyze_command.h"
#include "cli/bake_command.h"
#include "cli/bench_command.h"
#include "cli/compare_command.h"
#include "cli/emit_command.h"
#include "cli/eval_command.h"
#include "cli/field_options.h"
#include "cli/list_command.h"
#include "cli/render_command.h"

namespace {

using noisegen::cli::Action;

// Every command, in help order.
constexpr void (*kCommands[])(CLI::App&, Action&) = {
    noisegen::cli::registerRender,  noisegen::cli::registerList,    noisegen::cli::registerEval,
    noisegen::cli::registerCompare, noisegen::cli::registerEmit,    noisegen::cli::registerBench,
    noisegen::cli::registerBake,    noisegen::cli::registerAnalyze,
};

std::string commandNames(const CLI::App& app) {
  std::string known;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    known += (known.empty() ? "" : ", ") + command->get_name();
  }
  return known;
}

bool isCommand(const CLI::App& app, const char* word) {
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (command->get_name() == word) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace noisegen::cli;
  CLI::App app("noisegen: specialized GLSL/SPIR-V noise, rendered on Vulkan", "noisegen");
  app.set_version_flag("--version", "noisegen " NOISEGEN_VERSION);
  app.require_subcommand(1);
  Action action;
  for (auto add : kCommands) add(app, action);
  // No arguments: the usage, on stderr (a command is required, so exit 2).
  if (argc == 1) {
    std::fputs(app.help().c_str(), stderr);
    return kExitUsage;
  }
  // CLI11 reports an unknown command word only as "A subcommand is required".
  if (argv[1][0] != '-' && !isCommand(app, argv[1])) {
    std::fprintf(stderr, "noisegen: error: unknown command '%s' (commands: %s)\n", argv[1],
                 commandNames(app).c_str());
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
