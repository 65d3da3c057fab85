// `noisegen bake`: the lookup textures a texture-based split reads, written
// as one EXR file (one part per texture, named channels, float32 or float16
// exactly as the bake shader produced them) plus a JSON sidecar with what an
// engine needs to sample them (docs/splits.md). The EXR reads back into the
// same texels, and `render --lookup` uploads them instead of baking.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "run/lookup_textures.h"
#include "util/result.h"
#include "variant/variant.h"

namespace noisegen {

// lut.exr -> lut.json
std::filesystem::path sidecarPath(const std::filesystem::path& exr);

// The sidecar's JSON text for `data` baked for `variant`.
std::string bakeSidecar(const Variant& variant, const SplitOptions& options,
                        const std::vector<LookupData>& data);

// Writes the EXR and its sidecar; both go to temporary files first, so a
// failure leaves neither.
Status writeBake(const std::filesystem::path& exr, const Variant& variant,
                 const SplitOptions& options, const std::vector<LookupData>& data);

struct BakeRequest;

// `noisegen bake` as a library call: the request's lookup textures baked on
// its device and written (EXR and sidecar, both or neither); returns what
// was baked.
Result<std::vector<LookupDesc>> bakeToFile(const BakeRequest& request);

struct BakedFile {
  std::string variant;  // canonical name recorded in the EXR header
  SplitOptions options;
  std::vector<LookupData> lookups;
};

// Reads a file written by writeBake() back into the texels of `variant`'s
// lookups; the error says what does not match (variant, parts, sizes,
// channels). Factorized textures do not depend on the seed, so any seed of
// the baked variant is accepted for them.
Result<BakedFile> readBake(const std::filesystem::path& exr, const Variant& variant);

}  // namespace noisegen
