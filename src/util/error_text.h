// Error messages as a front end shows them: the field references of the
// library's messages ("{octaves}", util/result.h) spelled the front end's way,
// e.g. "--octaves" on the command line or "outputs[2].octaves" in a manifest.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "util/result.h"

namespace noisegen {

// How a front end names field `name`.
using FieldSpelling = std::function<std::string(std::string_view name)>;

// The field's own name, for messages read outside any front end.
std::string plainFieldName(std::string_view name);

// `message` with every "{name}" whose name is a field name (lower-case
// letters, digits, '-' and '_') replaced by spell(name); other braces stay.
std::string spellFields(std::string_view message, const FieldSpelling& spell);

// spellFields() with plainFieldName(): "octaves 0: must be 1 to 16".
std::string plainText(const Error& error);

// A token quoted for an error message: the whole of a short one, the first
// 40 characters and "..." of a long one, so a 10 MB token gives a short line.
std::string quoteToken(std::string_view text);

}  // namespace noisegen
