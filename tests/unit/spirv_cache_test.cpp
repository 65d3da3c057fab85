// The SPIR-V cache (compile/spirv_cache.h): hits return the compiled words,
// and every entry it cannot trust is a miss that is rebuilt.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "compile/compile.h"
#include "compile/spirv_cache.h"

namespace noisegen {
namespace {

namespace fs = std::filesystem;

constexpr const char* kShader = R"(#version 450
layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Out { float values[]; };
void main() { values[gl_GlobalInvocationID.x] = 1.5; }
)";

class SpirvCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/noisegen-cache-test-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    root_ = pattern;
    dir_ = root_ / "cache";
  }
  void TearDown() override {
    disableSpirvCache();
    fs::remove_all(root_);
  }

  std::vector<fs::path> entries() const {
    std::vector<fs::path> out;
    for (const auto& item : fs::directory_iterator(dir_)) out.push_back(item.path());
    return out;
  }
  static std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  static void write(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  }

  fs::path root_;
  fs::path dir_;
};

TEST_F(SpirvCacheTest, StoresAndFindsTheWordsUnderTheirKey) {
  ASSERT_TRUE(enableSpirvCache({dir_}));
  EXPECT_EQ((fs::status(dir_).permissions() & fs::perms::all), fs::perms::owner_all);
  EXPECT_FALSE(loadCachedSpirv("key a"));
  const std::vector<std::uint32_t> words = {0x07230203, 1, 2, 3};
  storeCachedSpirv("key a", words);
  EXPECT_EQ(loadCachedSpirv("key a"), words);
  EXPECT_FALSE(loadCachedSpirv("key b"));
  disableSpirvCache();
  EXPECT_FALSE(loadCachedSpirv("key a"));
}

// compileCompute stores what it compiles; the hit gives the same words.
TEST_F(SpirvCacheTest, CompileComputeReusesItsEntry) {
  ASSERT_TRUE(enableSpirvCache({dir_}));
  auto first = compileCompute(kShader, "test.comp");
  ASSERT_TRUE(first.ok()) << first.error().message;
  ASSERT_EQ(entries().size(), 1u);
  auto second = compileCompute(kShader, "test.comp");
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(first->words, second->words);
  // Other options are another entry.
  auto optimized = compileCompute(kShader, "test.comp", {TargetEnv::vulkan1_0, true});
  ASSERT_TRUE(optimized.ok());
  EXPECT_EQ(entries().size(), 2u);
}

// A flipped byte, a truncation or another key's entry under this name is a
// miss; compiling again replaces the entry.
TEST_F(SpirvCacheTest, BadEntriesAreMissesAndRebuilt) {
  ASSERT_TRUE(enableSpirvCache({dir_}));
  auto compiled = compileCompute(kShader, "test.comp");
  ASSERT_TRUE(compiled.ok());
  const fs::path entry = entries().at(0);
  const std::string good = read(entry);
  const std::string key = good.substr(16, good.size() - 16 - 8 - 8 - compiled->words.size() * 4);

  std::string flipped = good;
  flipped[flipped.size() - 20] ^= 0x40;
  write(entry, flipped);
  EXPECT_FALSE(loadCachedSpirv(key)) << "flipped byte";

  write(entry, good.substr(0, good.size() / 2));
  EXPECT_FALSE(loadCachedSpirv(key)) << "truncated";

  // Another key's entry under this file name (a hash collision, a foreign
  // file): the stored key differs, so it is a miss.
  storeCachedSpirv("another key", compiled->words);
  fs::path other;
  for (const fs::path& path : entries()) {
    if (path != entry) other = path;
  }
  ASSERT_FALSE(other.empty());
  fs::copy_file(other, entry, fs::copy_options::overwrite_existing);
  EXPECT_FALSE(loadCachedSpirv(key)) << "foreign entry";

  auto again = compileCompute(kShader, "test.comp");
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->words, compiled->words);
  EXPECT_EQ(read(entry), good) << "the entry was not rebuilt";
  EXPECT_TRUE(loadCachedSpirv(key));
}

// A link in the folder is never followed (it could point anywhere).
TEST_F(SpirvCacheTest, ALinkedEntryIsAMiss) {
  ASSERT_TRUE(enableSpirvCache({dir_}));
  storeCachedSpirv("k", {0x07230203, 7});
  const fs::path entry = entries().at(0);
  fs::rename(entry, root_ / "elsewhere.spv");
  fs::create_symlink(root_ / "elsewhere.spv", entry);
  EXPECT_FALSE(loadCachedSpirv("k"));
}

// A folder others can write, or another user's, is not used.
TEST_F(SpirvCacheTest, UnsafeFoldersAreNotUsed) {
  fs::create_directories(dir_);
  ::chmod(dir_.c_str(), 0777);
  EXPECT_FALSE(enableSpirvCache({dir_}));
  storeCachedSpirv("k", {0x07230203, 7});
  EXPECT_TRUE(entries().empty());
  ::chmod(dir_.c_str(), 0700);
  EXPECT_TRUE(enableSpirvCache({dir_}));
  if (::geteuid() == 0) {  // only root can give a folder away
    ASSERT_EQ(::chown(dir_.c_str(), 12345, 12345), 0);
    EXPECT_FALSE(enableSpirvCache({dir_}));
  }
  write(root_ / "a-file", "x");
  EXPECT_FALSE(enableSpirvCache({root_ / "a-file"}));
}

// Past the bound the least recently used entries go; the newest stays.
TEST_F(SpirvCacheTest, SizeIsBoundedLeastRecentlyUsedFirst) {
  const std::vector<std::uint32_t> words(256, 0x07230203);  // ~1 KiB entries
  ASSERT_TRUE(enableSpirvCache({dir_, 8 * 1024}));
  for (int i = 0; i < 40; ++i) storeCachedSpirv("key " + std::to_string(i), words);
  std::uint64_t total = 0;
  for (const fs::path& path : entries()) total += fs::file_size(path);
  EXPECT_LE(total, 8u * 1024u);
  EXPECT_GE(entries().size(), 2u);
  EXPECT_TRUE(loadCachedSpirv("key 39"));
  EXPECT_FALSE(loadCachedSpirv("key 0"));
}

TEST_F(SpirvCacheTest, TheDefaultFolderFollowsXdgThenHome) {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  const std::string savedXdg = xdg ? xdg : "";
  const std::string savedHome = home ? home : "";
  ::setenv("XDG_CACHE_HOME", "/x/cache", 1);
  EXPECT_EQ(defaultSpirvCacheDirectory(), fs::path("/x/cache/noisegen"));
  ::setenv("XDG_CACHE_HOME", "relative", 1);  // the spec ignores relative paths
  ::setenv("HOME", "/home/u", 1);
  EXPECT_EQ(defaultSpirvCacheDirectory(), fs::path("/home/u/.cache/noisegen"));
  if (xdg) ::setenv("XDG_CACHE_HOME", savedXdg.c_str(), 1);
  if (home) ::setenv("HOME", savedHome.c_str(), 1);
}

}  // namespace
}  // namespace noisegen
