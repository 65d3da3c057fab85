// Shared by the CLI tests: runs the built noisegen binary in a fresh, empty
// working folder per test and checks what it printed and left behind.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "cli/run_process.h"

namespace noisegen::test {

namespace fs = std::filesystem;

inline constexpr const char* kBinary = NOISEGEN_BINARY;
inline constexpr const char* kErrorPrefix = "noisegen: error: ";
inline const std::vector<std::string> kNoVulkan = {"VK_ICD_FILENAMES=/nonexistent.json",
                                                   "VK_DRIVER_FILES=/nonexistent.json"};
inline const std::vector<std::string> kPresetNames = {"original", "improved", "corner", "modified"};

inline std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

inline std::string describe(const ProcessResult& r) {
  return "command: noisegen " + r.command + "\nexit status: " + std::to_string(r.exitStatus) +
         (r.signal != 0 ? " (signal " + std::to_string(r.signal) + ")" : "") +
         (r.timedOut ? " (timed out)" : "") + "\nstdout:\n" + r.out + "\nstderr:\n" + r.err;
}

// Exactly one line on stderr, "noisegen: error: ...", mentioning each of `parts`.
inline void expectOneErrorLine(const ProcessResult& r, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.err.rfind(kErrorPrefix, 0), 0u) << describe(r);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << describe(r);
  EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n') << describe(r);
  for (const std::string& part : parts) {
    EXPECT_TRUE(contains(r.err, part)) << "stderr should mention '" << part << "'\n" << describe(r);
  }
}

// A parsed .npy file: float32, shape (height, width).
struct Npy {
  std::size_t headerSize = 0;
  std::string header;
  std::vector<float> values;
};

inline bool parseNpy(const std::string& bytes, Npy& npy) {
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0 || bytes[6] != 1) return false;
  const auto low = static_cast<unsigned char>(bytes[8]);
  const auto high = static_cast<unsigned char>(bytes[9]);
  const std::size_t headerLength = low + 256u * high;
  npy.headerSize = 10 + headerLength;
  if (bytes.size() < npy.headerSize || (bytes.size() - npy.headerSize) % 4 != 0) return false;
  npy.header = bytes.substr(10, headerLength);
  npy.values.resize((bytes.size() - npy.headerSize) / 4);
  std::memcpy(npy.values.data(), bytes.data() + npy.headerSize, npy.values.size() * 4);
  return true;
}

inline std::uint32_t bigEndian32(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i)
    value = (value << 8) | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

class CliTest : public testing::Test {
 protected:
  void SetUp() override {
    const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name) {
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    root_ =
        fs::path(testing::TempDir()) / ("noisegen_cli_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(work());
    fs::create_directories(root_ / "io");
    fs::create_directories(root_ / "cache");
  }

  void TearDown() override {
    // Kept on failure, for a look at what the command left.
    if (!HasFailure()) fs::remove_all(root_);
  }

  fs::path work() const { return root_ / "work"; }

  ProcessResult run(const std::vector<std::string>& args, const std::string& stdinText = {},
                    const std::vector<std::string>& environment = {}) const {
    ProcessOptions options;
    options.workDir = work();
    options.ioDir = root_ / "io";
    options.stdinText = stdinText;
    options.environment = environment;
    options.environment.push_back("XDG_CACHE_HOME=" + (root_ / "cache").string());
    std::vector<std::string> argv{kBinary};
    argv.insert(argv.end(), args.begin(), args.end());
    ProcessResult result = runProcess(argv, options);
    result.command = result.command.substr(std::string(kBinary).size());
    if (!result.command.empty()) result.command.erase(0, 1);
    return result;
  }

  // Every entry in the working folder, hidden ones (temporaries) included.
  std::vector<std::string> workEntries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(work())) {
      names.push_back(fs::relative(entry.path(), work()).string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  std::string read(const std::string& name) const { return readWholeFile(work() / name); }

  void write(const std::string& name, const std::string& bytes) const {
    std::ofstream out(work() / name, std::ios::binary | std::ios::trunc);
    out << bytes;
  }

  // Renders one .npy and returns its values; fails the test on any error.
  std::vector<float> renderNpy(std::vector<std::string> args,
                               const std::string& name = "r.npy") const {
    args.insert(args.begin(), {"render", "-o", name});
    const ProcessResult r = run(args);
    EXPECT_EQ(r.exitStatus, 0) << describe(r);
    Npy npy;
    EXPECT_TRUE(parseNpy(read(name), npy)) << describe(r);
    return npy.values;
  }

  // Values printed by `eval`, one per line.
  static std::vector<double> parseValues(const ProcessResult& r) {
    std::vector<double> values;
    for (const std::string& line : splitLines(r.out)) {
      char* end = nullptr;
      values.push_back(std::strtod(line.c_str(), &end));
      EXPECT_TRUE(end != line.c_str() && *end == '\0') << "not a number: '" << line << "'\n"
                                                       << describe(r);
    }
    return values;
  }

 private:
  fs::path root_;
};

}  // namespace noisegen::test
