// Manifests: many outputs of one command in one run, as a JSON object whose
// array (emit's "outputs", render's "renders") holds one object per output,
// keyed by the command's flags without the dashes and with '_' for '-'
// ("target_env"). Each entry becomes the Fields its flags would give, so one
// request parser reads both (docs/build-integration.md, docs/cli.md).
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "request/fields.h"
#include "util/result.h"

namespace noisegen {

// The manifest key of field `name`: "target-env" -> "target_env".
std::string manifestKey(std::string_view name);

struct ManifestEntryFields {
  std::string source;  // "m.json"
  std::string index;   // "outputs[2]"
  Fields fields;
};

// The entries of `arrayKey` in the manifest `text` (read from `source`), as
// `command`'s fields; a key that names no field of `command`, or one that
// `allowed` refuses (a whole-run option), is an unknown key. Strings are
// taken as they are, numbers in JSON's spelling, flags as true or false.
Result<std::vector<ManifestEntryFields>> manifestEntries(
    std::string_view text, std::string_view source, std::string_view arrayKey, Command command,
    const std::function<bool(const FieldInfo&)>& allowed);

// An entry's error with its fields spelled as keys of that entry:
// "m.json: outputs[2].octaves 40: must be 1 to 16".
Error entryError(const ManifestEntryFields& entry, const Error& error);

// With a manifest each entry gives its own per-output fields: the first of
// `fields` that `perOutput` names is refused on the command line.
Status checkManifestAlone(const Fields& fields,
                          const std::function<bool(const FieldInfo&)>& perOutput);

}  // namespace noisegen
