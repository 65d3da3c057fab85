// An on-disk cache of compiled SPIR-V. glslang's set-up and compile are most
// of a small render's time (about 200 of 300 ms for 512x512 on lavapipe), and
// the same variant is compiled again on every run.
//
// An entry is keyed by everything the SPIR-V depends on: the generated source
// and its name, the target environment, the optimizer switch, and the
// versions of noisegen and glslang. The whole key is stored in the entry and
// compared byte for byte on a hit (the file name is only its hash), and the
// words carry a checksum, so a corrupt, truncated, foreign or colliding entry
// is a miss, rebuilt and replaced. Entries are written to a temporary and
// renamed, so concurrent processes never read half an entry. The folder must
// belong to the user and be writable by no one else; otherwise the cache is
// not used (another user's files are never read). Its size is bounded: past
// the bound the least recently used entries are removed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

namespace noisegen {

struct SpirvCacheOptions {
  std::filesystem::path directory;
  std::uint64_t maxBytes = std::uint64_t(64) << 20;
};

// $XDG_CACHE_HOME/noisegen, else $HOME/.cache/noisegen; none when neither
// variable is set to an absolute path.
std::optional<std::filesystem::path> defaultSpirvCacheDirectory();

// Turns the cache on for this process (compileCompute consults it); the
// folder is created (mode 0700) when missing. Returns false, leaving the
// cache off, when the folder cannot be made or is not safe to use.
bool enableSpirvCache(const SpirvCacheOptions& options);
void disableSpirvCache();

// The words stored under `key`, or none (cache off, missing or bad entry).
std::optional<std::vector<std::uint32_t>> loadCachedSpirv(std::string_view key);

// Stores `words` under `key` when the cache is on; failures are silent (the
// cache only saves time).
void storeCachedSpirv(std::string_view key, const std::vector<std::uint32_t>& words);

}  // namespace noisegen
