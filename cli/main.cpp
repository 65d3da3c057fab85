// noisegen: a thin executable over noisegen::core. Each subcommand lives in
// its own file; this file parses and maps CLI11's errors to one-line messages
// with exit status 2.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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
#include "cli/stats_command.h"
#include "io/temporaries.h"
#include "vk/context.h"

namespace {

using noisegen::cli::Action;

// Every command, in help order.
constexpr void (*kCommands[])(CLI::App&, Action&) = {
    noisegen::cli::registerRender,  noisegen::cli::registerList,    noisegen::cli::registerEval,
    noisegen::cli::registerCompare, noisegen::cli::registerEmit,    noisegen::cli::registerBench,
    noisegen::cli::registerBake,    noisegen::cli::registerAnalyze, noisegen::cli::registerStats,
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

// A closed standard stream would hand its number to the next file opened:
// an output's temporary would become "stdout". So each closed one is
// occupied: stdin and stderr by /dev/null, stdout by /dev/full, so that
// anything printed fails and is reported (exit 1) instead of vanishing.
bool occupyClosedStandardStreams() {
  const char* replacement[] = {"/dev/null", "/dev/full", "/dev/null"};
  bool stdoutClosed = false;
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    const int opened = ::open(replacement[fd], fd == 0 ? O_RDONLY : O_WRONLY);
    if (opened >= 0 && opened != fd) {
      ::dup2(opened, fd);
      ::close(opened);
    }
    stdoutClosed |= fd == 1;
  }
  return stdoutClosed;
}

// What a command printed must have reached stdout: a full disk, a closed
// pipe end or /dev/full is a failure, not a silent success.
// A hung device still writes into memory that returning would free, so the
// command ends here: one line, the temporaries removed, exit 1.
[[noreturn]] void exitOnHungDevice(const std::string& message) {
  std::fprintf(stderr, "noisegen: error: %s\n", message.c_str());
  std::fflush(stderr);
  noisegen::io::removeTemporariesNow();
  std::_Exit(noisegen::cli::kExitRuntime);
}

int checkStandardOutput(int status, bool stdoutClosed) {
  if (std::fflush(stdout) == 0 && std::ferror(stdout) == 0) return status;
  if (status != 0) return status;  // the command has reported its own failure
  const std::string why = stdoutClosed ? "it is closed" : std::strerror(errno);
  std::fprintf(stderr, "noisegen: error: cannot write to standard output: %s\n", why.c_str());
  return noisegen::cli::kExitRuntime;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace noisegen::cli;
  const bool stdoutClosed = occupyClosedStandardStreams();
  noisegen::io::removeTemporariesOnSignals();
  noisegen::vk::setDeviceHungHandler(exitOnHungDevice);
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
  return checkStandardOutput(action ? action() : kExitUsage, stdoutClosed);
}
