// noisegen: a thin executable over noisegen::core. Each subcommand lives in
// its own file; this file parses and maps CLI11's errors to one-line messages
// with exit status 2.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "cli/bench_command.h"
#include "cli/common.h"
#include "cli/compare_command.h"
#include "cli/emit_command.h"
#include "cli/eval_command.h"
#include "cli/list_command.h"
#include "cli/render_command.h"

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
  try {
    app.parse(argc, argv);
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
