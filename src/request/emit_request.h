// `noisegen emit` requests, read once from fields whichever front end gave
// them: the command line's flags, or a manifest entry's keys (the same
// names, with '_' for '-': "target_env"), so a manifest can say everything a
// flag can.
#pragma once

#include <string_view>
#include <vector>

#include "request/fields.h"
#include "request/manifest.h"
#include "run/emit.h"
#include "util/result.h"

namespace noisegen {

// One output: the variant, the form, format and bindings, the output path
// and the metadata path; checked (checkEmitRequest) and the paths' folders
// too.
Result<ManifestEntry> emitEntryFromFields(const Fields& fields);

// {"outputs": [{"spec": "...", "output": "x.spv", ...}, ...]}: each entry's
// keys are emit fields (docs/build-integration.md). Errors name the source,
// the entry and the key: "m.json: outputs[2].octaves 0: must be 1 to 16".
Result<std::vector<ManifestEntry>> parseManifest(std::string_view text, std::string_view source);

}  // namespace noisegen
