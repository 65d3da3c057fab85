// Which variants `noisegen bench` times: by default every preset in every
// dimension and every split that validate() accepts, straight from the
// registry, so a new preset or split joins the benchmark by itself.
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

#include "util/result.h"
#include "variant/variant.h"

namespace noisegen::bench {

// Presets x dims 1-4 x splits, in that nesting order, skipping the
// combinations validate() refuses; then, likewise, the default variant in
// each family no preset names (value noise; familiesWithoutPreset()).
std::vector<Variant> defaultMatrix();

// The default variant (Variant{}) in each family that no preset names.
std::vector<Variant> familiesWithoutPreset();

// A JSON array of canonical names, e.g. ["d3-corner-mod61-quintic-compute"].
// `origin` prefixes the messages ("--matrix m.json"); a name that does not
// parse or validate is a usage error naming its index.
Result<std::vector<Variant>> parseMatrix(std::string_view json, std::string_view origin);

// Reads and parses a matrix file; an unreadable file is a usage error.
Result<std::vector<Variant>> readMatrixFile(const std::filesystem::path& path);

}  // namespace noisegen::bench
