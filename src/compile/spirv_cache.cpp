#include "compile/spirv_cache.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <system_error>

#include "io/temporaries.h"

namespace noisegen {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[8] = {'N', 'G', 'S', 'P', 'V', '1', '\0', '\0'};
constexpr std::uint32_t kSpirvMagic = 0x07230203;
constexpr std::uint64_t kMaxEntryBytes = std::uint64_t(16) << 20;

std::mutex cacheMutex;
std::optional<SpirvCacheOptions> activeCache;

// FNV-1a, 64 bits: names the entry and checks its words. Not a defence
// against forgery: the folder is the user's own (see safeFolder).
std::uint64_t fnv1a(const void* data, std::size_t size,
                    std::uint64_t hash = 14695981039346656037u) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= 1099511628211u;
  }
  return hash;
}

fs::path entryPath(const fs::path& directory, std::string_view key) {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.spv",
                static_cast<unsigned long long>(fnv1a(key.data(), key.size())));
  return directory / name;
}

// Ours and writable by no one else: a folder another user can write could
// hold entries we did not make.
bool safeFolder(const fs::path& directory) {
  struct stat info {};
  if (::stat(directory.c_str(), &info) != 0) return false;
  return S_ISDIR(info.st_mode) && info.st_uid == ::geteuid() && (info.st_mode & 022) == 0;
}

bool makeFolder(const fs::path& directory) {
  std::error_code error;
  if (fs::exists(directory, error)) return safeFolder(directory);
  const fs::path parent = directory.parent_path();
  if (!parent.empty() && parent != directory && !fs::exists(parent, error) && !makeFolder(parent)) {
    return false;
  }
  if (::mkdir(directory.c_str(), 0700) != 0 && errno != EEXIST) return false;
  return safeFolder(directory);
}

void appendU64(std::string& out, std::uint64_t value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

bool readU64(std::string_view& in, std::uint64_t& value) {
  if (in.size() < sizeof value) return false;
  std::memcpy(&value, in.data(), sizeof value);
  in.remove_prefix(sizeof value);
  return true;
}

// The whole file, when it is a regular file of ours within the bound.
std::optional<std::string> readEntry(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  struct stat info {};
  std::string bytes;
  bool ok = ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && info.st_uid == ::geteuid() &&
            std::uint64_t(info.st_size) <= kMaxEntryBytes;
  if (ok) {
    bytes.resize(std::size_t(info.st_size));
    std::size_t done = 0;
    while (ok && done < bytes.size()) {
      const ssize_t got = ::read(fd, bytes.data() + done, bytes.size() - done);
      ok = got > 0;
      if (ok) done += std::size_t(got);
    }
  }
  ::close(fd);
  if (!ok) return std::nullopt;
  return bytes;
}

std::optional<std::vector<std::uint32_t>> parseEntry(std::string_view in, std::string_view key) {
  if (in.size() < sizeof kMagic || std::memcmp(in.data(), kMagic, sizeof kMagic) != 0) {
    return std::nullopt;
  }
  in.remove_prefix(sizeof kMagic);
  std::uint64_t keySize = 0;
  if (!readU64(in, keySize) || keySize != key.size() || in.size() < keySize ||
      in.substr(0, keySize) != key) {
    return std::nullopt;
  }
  in.remove_prefix(keySize);
  std::uint64_t wordCount = 0;
  if (!readU64(in, wordCount) || wordCount == 0 || in.size() != wordCount * 4 + 8) {
    return std::nullopt;
  }
  std::vector<std::uint32_t> words(wordCount);
  std::memcpy(words.data(), in.data(), wordCount * 4);
  in.remove_prefix(wordCount * 4);
  std::uint64_t checksum = 0;
  readU64(in, checksum);
  if (checksum != fnv1a(words.data(), words.size() * 4) || words[0] != kSpirvMagic) {
    return std::nullopt;
  }
  return words;
}

// Removes the least recently used entries until the folder holds at most
// three quarters of the bound (so it is not trimmed on every store).
void trim(const SpirvCacheOptions& cache) {
  struct Entry {
    fs::path path;
    fs::file_time_type used;
    std::uint64_t bytes;
  };
  std::vector<Entry> entries;
  std::uint64_t total = 0;
  std::error_code error;
  for (const fs::directory_entry& item : fs::directory_iterator(cache.directory, error)) {
    if (item.path().extension() != ".spv" || !item.is_regular_file(error)) continue;
    const std::uint64_t bytes = item.file_size(error);
    if (error) continue;
    entries.push_back({item.path(), item.last_write_time(error), bytes});
    total += bytes;
  }
  if (total <= cache.maxBytes) return;
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.used < b.used; });
  for (const Entry& entry : entries) {
    if (total <= cache.maxBytes / 4 * 3) break;
    if (fs::remove(entry.path, error)) total -= entry.bytes;
  }
}

}  // namespace

std::optional<fs::path> defaultSpirvCacheDirectory() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg != nullptr && xdg[0] == '/') return fs::path(xdg) / "noisegen";
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] == '/') return fs::path(home) / ".cache" / "noisegen";
  return std::nullopt;
}

bool enableSpirvCache(const SpirvCacheOptions& options) {
  std::lock_guard lock(cacheMutex);
  activeCache.reset();
  if (options.directory.empty() || !makeFolder(options.directory)) return false;
  activeCache = options;
  return true;
}

void disableSpirvCache() {
  std::lock_guard lock(cacheMutex);
  activeCache.reset();
}

std::optional<std::vector<std::uint32_t>> loadCachedSpirv(std::string_view key) {
  std::lock_guard lock(cacheMutex);
  if (!activeCache) return std::nullopt;
  const fs::path path = entryPath(activeCache->directory, key);
  const auto bytes = readEntry(path);
  if (!bytes) return std::nullopt;
  auto words = parseEntry(*bytes, key);
  // A hit is a use: least recently used entries go first when trimming.
  if (words) ::utimensat(AT_FDCWD, path.c_str(), nullptr, AT_SYMLINK_NOFOLLOW);
  return words;
}

void storeCachedSpirv(std::string_view key, const std::vector<std::uint32_t>& words) {
  std::lock_guard lock(cacheMutex);
  if (!activeCache || words.empty()) return;
  std::string bytes(kMagic, sizeof kMagic);
  appendU64(bytes, key.size());
  bytes.append(key);
  appendU64(bytes, words.size());
  bytes.append(reinterpret_cast<const char*>(words.data()), words.size() * 4);
  appendU64(bytes, fnv1a(words.data(), words.size() * 4));
  if (bytes.size() > kMaxEntryBytes || bytes.size() > activeCache->maxBytes) return;

  std::string temporary = (activeCache->directory / ".entry.tmp-XXXXXX").string();
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) return;
  const int slot = io::registerTemporary(temporary.c_str());
  std::size_t done = 0;
  bool ok = true;
  while (ok && done < bytes.size()) {
    const ssize_t wrote = ::write(fd, bytes.data() + done, bytes.size() - done);
    ok = wrote > 0;
    if (ok) done += std::size_t(wrote);
  }
  ok = ::close(fd) == 0 && ok;
  const fs::path path = entryPath(activeCache->directory, key);
  if (!ok || ::rename(temporary.c_str(), path.c_str()) != 0) ::unlink(temporary.c_str());
  io::releaseTemporary(slot);
  trim(*activeCache);
}

}  // namespace noisegen
