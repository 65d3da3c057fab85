// A request as its user gave it, field by field, and the table of every
// field a command reads. The command line fills Fields from flags (one flag
// per field: --octaves is field "octaves"), a manifest from an entry's keys
// ("octaves"; "target_env" for field "target-env"); the request parsers
// (request/*_request.h) read them once, whichever front end filled them.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace noisegen {

enum class Command { render, eval, emit, bake, bench, compare, analyze, stats };

enum class FieldKind {
  text,  // one value
  flag,  // present or not ("true" / "false" in a manifest)
  list,  // repeatable; every value kept in order
};

struct FieldInfo {
  std::string name;  // "octaves"; the flag --octaves
  char shortName;    // 'o' for -o, else 0
  std::string group;
  FieldKind kind;
  std::string placeholder;  // "N", "NAME", "WxH"
  std::string help;
  std::string defaultText;  // "" when there is none
  std::vector<Command> commands;
  // A manifest entry may set it (emit's per-output fields).
  bool inManifest = false;
};

// Every field, in help order. Help texts and allowed lists come from the
// registry (variant/registry.h), so they follow it; help names other fields
// as "{name}", for the front end to spell.
std::span<const FieldInfo> requestFields();

// The field `name` as `command` reads it; nullptr if the command has none.
const FieldInfo* findField(Command command, std::string_view name);

// The fields of `command`, in help order.
std::vector<const FieldInfo*> fieldsOf(Command command);

std::string_view commandName(Command command);

class Fields {
 public:
  explicit Fields(Command command) : command_(command) {}

  Command command() const { return command_; }

  // Records a value the user gave; a list field keeps every value.
  void add(std::string name, std::string text);

  bool given(std::string_view name) const;
  // The last value given, or the field's default ("" when it has none).
  std::string text(std::string_view name) const;
  // Every value of a list field, in order.
  std::vector<std::string> all(std::string_view name) const;
  // The names given, in the order first given.
  std::vector<std::string> givenNames() const;

 private:
  Command command_;
  std::vector<std::pair<std::string, std::string>> values_;
};

}  // namespace noisegen
