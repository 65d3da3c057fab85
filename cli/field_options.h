// The command line's face of request fields (request/fields.h): one CLI11
// option per field a command reads, in the field table's help groups, and
// after parsing a Fields holding exactly what was given. Also how the command
// line spells a field in messages (--octaves, -o).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "request/fields.h"
#include "util/result.h"

namespace noisegen::cli {

// Exit statuses: 0 success, 1 runtime failure, 2 bad usage.
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitUsage = 2;

// A subcommand registers its options and sets the action main() runs.
using Action = std::function<int()>;

class FieldOptions {
 public:
  FieldOptions(CLI::App& command, Command which);
  FieldOptions(const FieldOptions&) = delete;
  FieldOptions& operator=(const FieldOptions&) = delete;

  // The fields given on the command line.
  Fields fields() const;

 private:
  struct Bound {
    const FieldInfo* info = nullptr;
    CLI::Option* option = nullptr;
    std::string value;
    std::vector<std::string> values;
    bool flag = false;
  };
  Command command_;
  std::vector<std::unique_ptr<Bound>> bound_;  // stable addresses for CLI11
};

// Registers subcommand `name` taking the fields of `which`; when it is
// chosen, main() runs `run` on the fields given.
void registerFieldCommand(CLI::App& app, Action& action, Command which, std::string description,
                          std::function<int(const Fields&)> run);

// "--octaves", "-o" (output), "-MD", "-MF".
std::string flagSpelling(std::string_view name);

// Prints "noisegen: error: <message>" with fields spelled as flags (the first
// line only for usage errors) and returns the exit status for the error's
// kind.
int reportError(const Error& error);

}  // namespace noisegen::cli
