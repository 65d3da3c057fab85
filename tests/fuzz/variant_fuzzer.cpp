// libFuzzer target for the two parsers that take a variant by name: parseVariant
// (the --spec option and every manifest entry) and parseManifest (the JSON of
// `noisegen emit --manifest`). The same bytes go to both.
//
// Bad input must come back as a Result error. A crash, a sanitizer report or
// an exception escaping either parser is a bug; so is an accepted name that
// does not print back the same (parseVariant promises to read canonical names
// exactly, and nothing else).
//
// With NOISEGEN_FUZZ_SEED_DIR set, the fuzzer instead writes one seed file per
// combination of the registry's axes (supported or not) into that folder and
// exits, so the seed corpus follows the registry (scripts/fuzz uses this).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>

#include "request/emit_request.h"
#include "variant/registry.h"
#include "variant/variant.h"

namespace {

// Not assert(): the fuzz build may define NDEBUG.
void require(bool condition) {
  if (!condition) std::abort();
}

void fuzzVariant(std::string_view name) {
  const auto variant = noisegen::parseVariant(name);
  if (!variant) {
    require(!variant.error().message.empty());
    return;
  }
  require(noisegen::validate(*variant).ok());
  require(noisegen::canonicalName(*variant) == name);
}

void fuzzManifest(std::string_view text) {
  const auto entries = noisegen::parseManifest(text, "fuzz.json");
  if (!entries) {
    require(entries.error().message.rfind("fuzz.json: ", 0) == 0);
    return;
  }
  for (const auto& entry : *entries) {
    require(!entry.output.empty());
    require(noisegen::checkEmitRequest(entry.request).ok());
  }
}

// Every dim x gradient x hash x fade x split: the supported names and each
// reason validate() refuses one.
void writeSeeds(const std::string& folder) {
  int count = 0;
  for (int dim = noisegen::kMinDim; dim <= noisegen::kMaxDim; ++dim) {
    for (const auto& gradient : noisegen::gradients()) {
      for (const auto& hash : noisegen::hashes()) {
        for (const auto& fade : noisegen::fades()) {
          for (const auto& split : noisegen::splits()) {
            const noisegen::Variant variant{dim,        gradient.value, hash.value,
                                            fade.value, split.value,    0};
            std::ofstream out(folder + "/name-" + std::to_string(count++), std::ios::binary);
            out << noisegen::canonicalName(variant);
            if (!out) {
              std::fprintf(stderr, "spec_fuzzer: error: cannot write seeds to %s\n",
                           folder.c_str());
              std::exit(1);
            }
          }
        }
      }
    }
  }
  std::fprintf(stderr, "spec_fuzzer: wrote %d seed names to %s\n", count, folder.c_str());
  std::exit(0);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* folder = std::getenv("NOISEGEN_FUZZ_SEED_DIR")) writeSeeds(folder);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fuzzVariant(text);
  fuzzManifest(text);
  return 0;
}
