#include "request/manifest.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "util/error_text.h"

namespace noisegen {
namespace {

using Json = nlohmann::json;

// A manifest value as field text: strings as they are, numbers in JSON's
// spelling, booleans for flags.
Result<std::string> valueText(const Json& value, const FieldInfo& info, const std::string& at) {
  if (info.kind == FieldKind::flag) {
    if (!value.is_boolean()) return usageError(at + ": expected true or false");
    return std::string(value.get<bool>() ? "true" : "false");
  }
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number()) return value.dump();
  return usageError(at + ": expected a string" +
                    std::string(info.placeholder == "N" ? " or a number" : ""));
}

Status addValues(Fields& fields, const FieldInfo& info, const Json& value, const std::string& at) {
  // A list field (render's outputs) may take an array of values.
  if (info.kind == FieldKind::list && value.is_array()) {
    for (const Json& item : value) NG_TRY(addValues(fields, info, item, at));
    return okStatus();
  }
  auto text = valueText(value, info, at);
  if (!text) return text.error();
  // A false flag is the flag left out.
  if (info.kind != FieldKind::flag || *text == "true") fields.add(info.name, *text);
  return okStatus();
}

Result<Fields> entryFields(const Json& item, const std::string& at, Command command,
                           const std::function<bool(const FieldInfo&)>& allowed) {
  Fields fields(command);
  if (!item.is_object()) return usageError(at + ": expected an object");
  for (const auto& [key, value] : item.items()) {
    std::string name = key;
    std::replace(name.begin(), name.end(), '_', '-');
    const FieldInfo* info = findField(command, name);
    if (info == nullptr || !allowed(*info) || key.find('-') != std::string::npos) {
      return usageError(at + ": unknown key \"" + key + "\"");
    }
    NG_TRY(addValues(fields, *info, value, at + "." + key));
  }
  if (!fields.given("output")) return usageError(at + ": \"output\" is required");
  return fields;
}

}  // namespace

std::string manifestKey(std::string_view name) {
  std::string key(name);
  std::replace(key.begin(), key.end(), '-', '_');
  return key;
}

Result<std::vector<ManifestEntryFields>> manifestEntries(
    std::string_view text, std::string_view source, std::string_view arrayKey, Command command,
    const std::function<bool(const FieldInfo&)>& allowed) {
  const std::string where(source);
  const std::string key(arrayKey);
  Json document;
  try {
    document = Json::parse(text);
  } catch (const Json::exception& error) {  // parse_error, and out_of_range for 1e999
    std::string message = error.what();
    return usageError(where + ": not valid JSON: " + message.substr(message.find(' ') + 1));
  }
  if (!document.is_object() || !document.contains(key) || !document[key].is_array()) {
    return usageError(where + ": expected an object with an \"" + key + "\" array");
  }
  std::vector<ManifestEntryFields> entries;
  const Json& items = document[key];
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string index = key + "[" + std::to_string(i) + "]";
    auto fields = entryFields(items[i], where + ": " + index, command, allowed);
    if (!fields) return fields.error();
    entries.push_back({where, index, std::move(*fields)});
  }
  return entries;
}

Error entryError(const ManifestEntryFields& entry, const Error& error) {
  return {error.kind, entry.source + ": " + spellFields(error.message, [&](std::string_view f) {
                        return entry.index + "." + manifestKey(f);
                      })};
}

Status checkManifestAlone(const Fields& fields,
                          const std::function<bool(const FieldInfo&)>& perOutput) {
  for (const std::string& name : fields.givenNames()) {
    const FieldInfo* info = findField(fields.command(), name);
    if (info != nullptr && perOutput(*info)) {
      return usageError(field(name) + ": with " + field("manifest") +
                        ", each entry gives its own (key \"" + manifestKey(name) + "\")");
    }
  }
  return okStatus();
}

}  // namespace noisegen
