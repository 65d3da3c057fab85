#include "cli/field_options.h"

#include <cstdio>
#include <cstdlib>

#include "compile/spirv_cache.h"
#include "io/temporaries.h"
#include "util/error_text.h"

namespace noisegen::cli {
namespace {

// CLI11 takes one-letter single-dash names only; main() turns -MD and -MF
// into these.
std::string optionNames(const FieldInfo& info) {
  if (info.name == "md") return "--MD";
  if (info.name == "mf") return "--MF";
  std::string names = "--" + info.name;
  if (info.shortName != 0) names = std::string("-") + info.shortName + "," + names;
  return names;
}

}  // namespace

FieldOptions::FieldOptions(CLI::App& command, Command which) : command_(which) {
  for (const FieldInfo* info : fieldsOf(which)) {
    auto bound = std::make_unique<Bound>();
    bound->info = info;
    const std::string names = optionNames(*info);
    const std::string help = spellFields(info->help, flagSpelling);
    if (info->kind == FieldKind::flag) {
      bound->option = command.add_flag(names, bound->flag, help);
    } else if (info->kind == FieldKind::list) {
      bound->option = command.add_option(names, bound->values, help);
    } else {
      bound->option = command.add_option(names, bound->value, help);
    }
    bound->option->group(info->group);
    if (!info->placeholder.empty()) bound->option->type_name(info->placeholder);
    if (!info->defaultText.empty()) bound->option->default_str(info->defaultText);
    bound_.push_back(std::move(bound));
  }
}

Fields FieldOptions::fields() const {
  Fields out(command_);
  for (const auto& bound : bound_) {
    if (bound->option->count() == 0) continue;
    const std::string& name = bound->info->name;
    switch (bound->info->kind) {
      case FieldKind::flag:
        out.add(name, "true");
        break;
      case FieldKind::list:
        for (const std::string& value : bound->values) out.add(name, value);
        break;
      case FieldKind::text:
        out.add(name, bound->value);
        break;
    }
  }
  return out;
}

namespace {

// Commands with --no-cache reuse compiled SPIR-V unless it is given or
// NOISEGEN_NO_CACHE is set (compile/spirv_cache.h); the others (bench times
// the compile) never do.
void useSpirvCache(Command which, const Fields& fields) {
  if (findField(which, "no-cache") == nullptr || fields.given("no-cache")) return;
  const char* off = std::getenv("NOISEGEN_NO_CACHE");
  if (off != nullptr && off[0] != '\0' && std::string_view(off) != "0") return;
  if (const auto directory = defaultSpirvCacheDirectory()) enableSpirvCache({*directory});
}

}  // namespace

void registerFieldCommand(CLI::App& app, Action& action, Command which, std::string description,
                          std::function<int(const Fields&)> run) {
  CLI::App* command = app.add_subcommand(std::string(commandName(which)), std::move(description));
  auto options = std::make_shared<FieldOptions>(*command, which);
  command->callback([options, run, which, &action] {
    action = [options, run, which] {
      const Fields fields = options->fields();
      useSpirvCache(which, fields);
      return run(fields);
    };
  });
}

std::string flagSpelling(std::string_view name) {
  if (name == "output") return "-o";
  if (name == "md") return "-MD";
  if (name == "mf") return "-MF";
  return "--" + std::string(name);
}

int reportError(const Error& error) {
  std::string message = spellFields(error.message, flagSpelling);
  if (error.kind == ErrorKind::usage) message = message.substr(0, message.find('\n'));
  std::fprintf(stderr, "noisegen: error: %s\n", message.c_str());
  return error.kind == ErrorKind::usage ? kExitUsage : kExitRuntime;
}

}  // namespace noisegen::cli
