#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <gtest/gtest.h>
#include <png.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "io/atomic_file.h"
#include "io/image_writer.h"
#include "io/points.h"

namespace noisegen::io {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writePlainFile(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::vector<std::string> listFolder(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

std::uint32_t bitsOf(float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}

// A fresh folder per test, removed afterwards.
class IoTest : public testing::Test {
 protected:
  void SetUp() override {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(testing::TempDir()) / ("noisegen-io-" + std::to_string(::getpid()) + "-" +
                                           info->test_suite_name() + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
};

// Distinct, awkward floats: signs, denormals, large magnitudes, fractions.
std::vector<float> testPixels(int width, int height, int channels) {
  std::vector<float> pixels(static_cast<std::size_t>(width) * height * channels);
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const float x = static_cast<float>(i);
    pixels[i] = (i % 7 == 0)   ? -x * 1e-3f
                : (i % 7 == 1) ? std::numeric_limits<float>::denorm_min() * x
                : (i % 7 == 2) ? 1e30f + x * 1e24f
                               : std::sin(x) / 3.0f;
  }
  pixels[3] = -0.0f;
  return pixels;
}

// Writes `pixels` in bands of `band` rows.
Status writeImage(const fs::path& path, const ImageDesc& desc, const std::vector<float>& pixels,
                  int band) {
  auto writer = openImageWriter(path, desc);
  if (!writer) return writer.error();
  const std::size_t rowFloats = static_cast<std::size_t>(desc.width) * desc.channels.size();
  for (int y = 0; y < desc.height; y += band) {
    const int rows = std::min(band, desc.height - y);
    NG_TRY((*writer)->writeRows(y, rows, pixels.data() + y * rowFloats));
  }
  return (*writer)->finish();
}

// ---- formatFromPath and openImageWriter's checks --------------------------

TEST(ImageFormat, FromExtensionIgnoringCase) {
  EXPECT_EQ(formatFromPath("a/b.exr"), ImageFormat::exr);
  EXPECT_EQ(formatFromPath("B.EXR"), ImageFormat::exr);
  EXPECT_EQ(formatFromPath("c.Png"), ImageFormat::png);
  EXPECT_EQ(formatFromPath("d.NPY"), ImageFormat::npy);
  EXPECT_EQ(formatFromPath("e.tif"), std::nullopt);
  EXPECT_EQ(formatFromPath("exr"), std::nullopt);
  EXPECT_EQ(formatFromPath("f.exr.gz"), std::nullopt);
}

TEST_F(IoTest, BadRequestsAreUsageErrorsAndCreateNothing) {
  const ImageDesc gray{4, 4, {"Y"}};
  struct Case {
    fs::path path;
    ImageDesc desc;
    const char* why;
  };
  const Case cases[] = {
      {dir_ / "x.tif", gray, "unknown image format"},
      {dir_ / "x.png", {4, 4, {"Y", "A"}}, "PNG takes 1, 3 or 4 channels, not 2"},
      {dir_ / "x.exr", {0, 4, {"Y"}}, "image size 0x4 must be positive"},
      {dir_ / "x.npy", {4, -1, {"Y"}}, "must be positive"},
      {dir_ / "x.exr", {4, 4, {}}, "at least one channel"},
      {dir_ / "x.exr", {4, 4, {"R", "R"}}, "channel 'R' appears twice"},
      {dir_ / "x.exr", {4, 4, {""}}, "must not be empty"},
  };
  for (const Case& c : cases) {
    auto writer = openImageWriter(c.path, c.desc);
    ASSERT_FALSE(writer.ok()) << c.why;
    EXPECT_EQ(writer.error().kind, ErrorKind::usage) << c.why;
    EXPECT_NE(writer.error().message.find(c.why), std::string::npos) << writer.error().message;
    EXPECT_NE(writer.error().message.find(c.path.string()), std::string::npos)
        << writer.error().message;
  }
  EXPECT_TRUE(listFolder(dir_).empty());
}

// ---- EXR --------------------------------------------------------------------

TEST_F(IoTest, ExrRoundTripIsBitExactAcrossBandsAndChannels) {
  const ImageDesc desc{7, 10, {"value", "dx", "dy"}};
  const std::vector<float> pixels = testPixels(desc.width, desc.height, 3);
  const fs::path path = dir_ / "noise.exr";
  const auto written = writeImage(path, desc, pixels, 3);  // bands of 3, 3, 3, 1
  ASSERT_TRUE(written.ok()) << written.error().message;

  Imf::InputFile file(path.c_str());
  const Imf::Header& header = file.header();
  EXPECT_EQ(header.compression(), Imf::NO_COMPRESSION);
  const Imath::Box2i window = header.dataWindow();
  EXPECT_EQ(window.min, Imath::V2i(0, 0));
  EXPECT_EQ(window.max, Imath::V2i(desc.width - 1, desc.height - 1));
  std::vector<std::string> names;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
    names.emplace_back(it.name());
    EXPECT_EQ(it.channel().type, Imf::FLOAT) << it.name();
  }
  EXPECT_EQ(names, (std::vector<std::string>{"dx", "dy", "value"}));  // EXR sorts by name

  std::vector<float> read(pixels.size(), 12345.0f);
  const std::size_t xStride = 3 * sizeof(float);
  Imf::FrameBuffer frame;
  for (std::size_t c = 0; c < 3; ++c) {
    frame.insert(desc.channels[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(read.data() + c),
                                              xStride, xStride * desc.width));
  }
  file.setFrameBuffer(frame);
  file.readPixels(0, desc.height - 1);
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    ASSERT_EQ(bitsOf(read[i]), bitsOf(pixels[i])) << "float " << i;
  }
}

// ---- PNG --------------------------------------------------------------------

struct PngImage {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  png_uint_32 format = 0;
  std::vector<png_byte> bytes;
};

// libpng's simplified API: reads without setjmp, in the file's own format.
PngImage readPng(const fs::path& path) {
  PngImage result;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    ADD_FAILURE() << "libpng: " << image.message;
    return result;
  }
  result.width = image.width;
  result.height = image.height;
  result.format = image.format;
  result.bytes.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, result.bytes.data(), 0, nullptr)) {
    ADD_FAILURE() << "libpng: " << image.message;
  }
  png_image_free(&image);
  return result;
}

TEST_F(IoTest, PngMapsMinusOneToOneOntoBytesWithClampAndNan) {
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> values = {-1.0f, 1.0f, 0.0f, 0.5f,          -0.5f,  2.0f,
                                     -3.0f, inf,  -inf, std::nanf(""), 0.999f, -0.999f};
  const std::vector<png_byte> expected = {0, 255, 128, 191, 64, 255, 0, 255, 0, 0, 255, 0};
  // Two rows written as two one-row bands: the second row is the first reversed.
  std::vector<float> pixels = values;
  pixels.insert(pixels.end(), values.rbegin(), values.rend());
  const ImageDesc desc{static_cast<int>(values.size()), 2, {"Y"}};
  const fs::path path = dir_ / "gray.png";
  const auto written = writeImage(path, desc, pixels, 1);
  ASSERT_TRUE(written.ok()) << written.error().message;

  const PngImage image = readPng(path);
  EXPECT_EQ(image.width, values.size());
  EXPECT_EQ(image.height, 2u);
  EXPECT_EQ(image.format, PNG_FORMAT_GRAY);
  std::vector<png_byte> want = expected;
  want.insert(want.end(), expected.rbegin(), expected.rend());
  EXPECT_EQ(image.bytes, want);
}

TEST_F(IoTest, PngChannelCountsGiveRgbAndRgba) {
  for (const auto& [channels, format] :
       {std::pair{std::vector<std::string>{"R", "G", "B"}, png_uint_32{PNG_FORMAT_RGB}},
        std::pair{std::vector<std::string>{"R", "G", "B", "A"}, png_uint_32{PNG_FORMAT_RGBA}}}) {
    const ImageDesc desc{3, 5, channels};
    const std::size_t count = 3 * 5 * channels.size();
    std::vector<float> pixels(count);
    std::vector<png_byte> want(count);
    for (std::size_t i = 0; i < count; ++i) {
      want[i] = static_cast<png_byte>(i * 4);
      pixels[i] = static_cast<float>(want[i]) / 127.5f - 1.0f;
    }
    const fs::path path = dir_ / ("c" + std::to_string(channels.size()) + ".png");
    const auto written = writeImage(path, desc, pixels, 2);
    ASSERT_TRUE(written.ok()) << written.error().message;
    const PngImage image = readPng(path);
    EXPECT_EQ(image.format, format);
    EXPECT_EQ(image.bytes, want);
  }
}

// ---- NPY --------------------------------------------------------------------

TEST_F(IoTest, NpyHeaderFollowsVersionOneAndDataFollowsIt) {
  struct Case {
    std::vector<std::string> channels;
    std::string shape;
  };
  for (const Case& c : {Case{{"Y"}, "(6, 5)"}, Case{{"R", "G", "B"}, "(6, 5, 3)"}}) {
    const ImageDesc desc{5, 6, c.channels};
    const std::vector<float> pixels = testPixels(5, 6, static_cast<int>(c.channels.size()));
    const fs::path path = dir_ / "data.npy";
    const auto written = writeImage(path, desc, pixels, 4);
    ASSERT_TRUE(written.ok()) << written.error().message;

    const std::string bytes = readFile(path);
    ASSERT_GE(bytes.size(), 10u);
    EXPECT_EQ(bytes.substr(0, 6), "\x93NUMPY");
    EXPECT_EQ(bytes[6], '\x01');
    EXPECT_EQ(bytes[7], '\x00');
    const std::size_t headerLength = static_cast<unsigned char>(bytes[8]) |
                                     static_cast<std::size_t>(static_cast<unsigned char>(bytes[9]))
                                         << 8;
    const std::size_t dataStart = 10 + headerLength;
    EXPECT_EQ(dataStart % 64, 0u);
    ASSERT_EQ(bytes.size(), dataStart + pixels.size() * sizeof(float));

    const std::string text = bytes.substr(10, headerLength);
    const std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': " + c.shape + ", }";
    EXPECT_EQ(text.substr(0, dict.size()), dict);
    EXPECT_EQ(text.back(), '\n');
    const std::string padding = text.substr(dict.size(), text.size() - dict.size() - 1);
    EXPECT_EQ(padding.find_first_not_of(' '), std::string::npos) << "'" << padding << "'";
    EXPECT_LT(padding.size(), 64u);

    std::vector<float> data(pixels.size());
    std::memcpy(data.data(), bytes.data() + dataStart, data.size() * sizeof(float));
    for (std::size_t i = 0; i < data.size(); ++i) {
      ASSERT_EQ(bitsOf(data[i]), bitsOf(pixels[i])) << "float " << i;
    }
  }
}

// ---- behavior shared by every format ----------------------------------------

struct FormatCase {
  const char* name;
  std::vector<std::string> channels;
};

const FormatCase kFormats[] = {
    {"exr", {"R", "G", "B"}}, {"png", {"R", "G", "B"}}, {"npy", {"R", "G", "B"}}};

TEST_F(IoTest, IdenticalInputGivesIdenticalBytes) {
  for (const FormatCase& f : kFormats) {
    const ImageDesc desc{9, 8, f.channels};
    const std::vector<float> pixels = testPixels(9, 8, 3);
    const fs::path first = dir_ / (std::string("first.") + f.name);
    const fs::path second = dir_ / "sub" / (std::string("second.") + f.name);
    fs::create_directories(second.parent_path());
    ASSERT_TRUE(writeImage(first, desc, pixels, 3).ok()) << f.name;
    // Different bands and a different name must not change the bytes either.
    ASSERT_TRUE(writeImage(second, desc, pixels, 8).ok()) << f.name;
    const std::string a = readFile(first);
    EXPECT_FALSE(a.empty()) << f.name;
    EXPECT_EQ(a, readFile(second)) << f.name;
  }
}

TEST_F(IoTest, WriterDestroyedMidwayLeavesPreviousFileAndNoTemporary) {
  for (const FormatCase& f : kFormats) {
    const ImageDesc desc{4, 6, f.channels};
    const std::vector<float> pixels = testPixels(4, 6, 3);
    const fs::path existing = dir_ / (std::string("old.") + f.name);
    const fs::path fresh = dir_ / (std::string("new.") + f.name);
    writePlainFile(existing, "previous content");
    for (const fs::path& path : {existing, fresh}) {
      auto writer = openImageWriter(path, desc);
      ASSERT_TRUE(writer.ok()) << writer.error().message;
      ASSERT_TRUE((*writer)->writeRows(0, 2, pixels.data()).ok()) << f.name;
      // The old file and the temporary, while the writer lives.
      EXPECT_EQ(listFolder(dir_).size(), 2u) << f.name;
    }
    EXPECT_EQ(readFile(existing), "previous content") << f.name;
    EXPECT_FALSE(fs::exists(fresh)) << f.name;
    EXPECT_EQ(listFolder(dir_), std::vector<std::string>{existing.filename()}) << f.name;
    fs::remove(existing);
  }
}

TEST_F(IoTest, MissingRowsFailFinishAndLeaveNoFile) {
  for (const FormatCase& f : kFormats) {
    const ImageDesc desc{4, 6, f.channels};
    const std::vector<float> pixels = testPixels(4, 6, 3);
    const fs::path path = dir_ / (std::string("short.") + f.name);
    auto writer = openImageWriter(path, desc);
    ASSERT_TRUE(writer.ok()) << writer.error().message;
    ASSERT_TRUE((*writer)->writeRows(0, 4, pixels.data()).ok()) << f.name;
    const auto finished = (*writer)->finish();
    ASSERT_FALSE(finished.ok()) << f.name;
    EXPECT_EQ(finished.error().kind, ErrorKind::runtime);
    EXPECT_NE(finished.error().message.find("only 4 of 6 rows"), std::string::npos)
        << finished.error().message;
    EXPECT_NE(finished.error().message.find(path.string()), std::string::npos);
    // Nothing left even before the writer is destroyed, and it stays failed.
    EXPECT_TRUE(listFolder(dir_).empty()) << f.name;
    EXPECT_FALSE((*writer)->writeRows(4, 2, pixels.data()).ok()) << f.name;
    EXPECT_FALSE((*writer)->finish().ok()) << f.name;
    EXPECT_TRUE(listFolder(dir_).empty()) << f.name;
  }
}

TEST_F(IoTest, BandsOutOfOrderOrPastTheEndFail) {
  const ImageDesc desc{4, 6, {"R", "G", "B"}};
  const std::vector<float> pixels = testPixels(4, 6, 3);
  struct Band {
    int y;
    int rows;
    const char* why;
  };
  for (const FormatCase& f : kFormats) {
    for (const Band& bad :
         {Band{3, 2, "out of order; expected row 2"}, Band{0, 2, "out of order; expected row 2"},
          Band{2, 5, "does not fit an image of 6 rows"}, Band{2, 0, "does not fit"}}) {
      const fs::path path = dir_ / (std::string("bad.") + f.name);
      auto writer = openImageWriter(path, desc);
      ASSERT_TRUE(writer.ok()) << writer.error().message;
      ASSERT_TRUE((*writer)->writeRows(0, 2, pixels.data()).ok());
      const auto wrote = (*writer)->writeRows(bad.y, bad.rows, pixels.data());
      ASSERT_FALSE(wrote.ok()) << f.name << " " << bad.why;
      EXPECT_EQ(wrote.error().kind, ErrorKind::runtime);
      EXPECT_NE(wrote.error().message.find(bad.why), std::string::npos) << wrote.error().message;
      EXPECT_FALSE((*writer)->finish().ok());
      EXPECT_TRUE(listFolder(dir_).empty()) << f.name;
    }
  }
}

TEST_F(IoTest, MissingFolderIsARuntimeErrorAndAFolderDestinationAUsageError) {
  for (const FormatCase& f : kFormats) {
    const fs::path missing = dir_ / "no-such-folder" / (std::string("x.") + f.name);
    auto writer = openImageWriter(missing, {2, 2, f.channels});
    ASSERT_FALSE(writer.ok()) << f.name;
    EXPECT_EQ(writer.error().kind, ErrorKind::runtime);
    EXPECT_EQ(writer.error().message,
              "cannot write '" + missing.string() + "': No such file or directory");

    const fs::path folder = dir_ / (std::string("folder.") + f.name);
    fs::create_directory(folder);
    auto onFolder = openImageWriter(folder, {2, 2, f.channels});
    ASSERT_FALSE(onFolder.ok()) << f.name;
    // A folder can never be an output: that is the caller's mistake (exit 2).
    EXPECT_EQ(onFolder.error().kind, ErrorKind::usage);
    EXPECT_EQ(onFolder.error().message,
              "cannot write '" + folder.string() + "': it is a directory");
    EXPECT_TRUE(fs::is_empty(folder));
    fs::remove(folder);
  }
  EXPECT_TRUE(listFolder(dir_).empty());
}

// Makes every write past `bytes` fail with EFBIG (no full disk needed) for
// the life of the object. SIGXFSZ is ignored meanwhile, so the failure is an
// error return rather than the signal's default of killing the process.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    previousHandler_ = std::signal(SIGXFSZ, SIG_IGN);
    ::getrlimit(RLIMIT_FSIZE, &previous_);
    rlimit limit = previous_;
    limit.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &previous_);
    std::signal(SIGXFSZ, previousHandler_);
  }

 private:
  rlimit previous_{};
  void (*previousHandler_)(int) = nullptr;
};

TEST_F(IoTest, WriteFailuresAreRuntimeErrorsNamingThePathAndLeaveNoFile) {
  for (const FormatCase& f : kFormats) {
    const ImageDesc desc{64, 64, f.channels};
    const std::vector<float> pixels = testPixels(64, 64, 3);
    const fs::path path = dir_ / (std::string("big.") + f.name);
    Status written = okStatus();
    {
      const FileSizeLimit limit(1024);
      written = writeImage(path, desc, pixels, 16);
    }
    ASSERT_FALSE(written.ok()) << f.name;
    EXPECT_EQ(written.error().kind, ErrorKind::runtime);
    EXPECT_EQ(written.error().message.rfind("cannot write '" + path.string() + "': ", 0), 0u)
        << written.error().message;
    EXPECT_NE(written.error().message.find(std::strerror(EFBIG)), std::string::npos)
        << written.error().message;
    EXPECT_TRUE(listFolder(dir_).empty()) << f.name;
    // The same writer code works once the limit is gone.
    ASSERT_TRUE(writeImage(path, desc, pixels, 16).ok()) << f.name;
    fs::remove(path);
  }
}

// Small enough that every pixel stays in stdio's buffer until OpenEXR seeks
// back to write its offset table from ~OutputFile, which swallows errors:
// the writer must still see the failure.
TEST_F(IoTest, ExrFailureWhileWritingTheOffsetTableIsReported) {
  const ImageDesc desc{16, 16, {"Y"}};
  const std::vector<float> pixels = testPixels(16, 16, 1);
  const fs::path path = dir_ / "late.exr";
  Status written = okStatus();
  {
    const FileSizeLimit limit(1024);
    written = writeImage(path, desc, pixels, 16);
  }
  ASSERT_FALSE(written.ok());
  EXPECT_EQ(written.error().message,
            "cannot write '" + path.string() + "': " + std::strerror(EFBIG));
  EXPECT_TRUE(listFolder(dir_).empty());
}

// ---- AtomicFile -------------------------------------------------------------

TEST_F(IoTest, AtomicFileUsesAHiddenTemporaryAndCommitsWithMode0644) {
  const fs::path path = dir_ / "out.txt";
  auto file = AtomicFile::create(path);
  ASSERT_TRUE(file.ok()) << file.error().message;
  const std::string temporary = file->temporaryPath().filename();
  EXPECT_EQ(temporary.rfind(".out.txt.tmp-", 0), 0u) << temporary;
  EXPECT_EQ(temporary.size(), std::string(".out.txt.tmp-XXXXXX").size());
  EXPECT_EQ(file->temporaryPath().parent_path(), dir_);
  EXPECT_EQ(listFolder(dir_), std::vector<std::string>{temporary});
  ASSERT_TRUE(file->write("hello").ok());
  EXPECT_FALSE(fs::exists(path));
  ASSERT_TRUE(file->commit().ok());
  EXPECT_FALSE(file->commit().ok());  // only once
  EXPECT_EQ(readFile(path), "hello");
  EXPECT_EQ(listFolder(dir_), std::vector<std::string>{"out.txt"});
  struct stat info {};
  ASSERT_EQ(::stat(path.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 07777, 0644u);
}

TEST_F(IoTest, AtomicFileUncommittedOrMovedFromRemovesOnlyItsTemporary) {
  const fs::path path = dir_ / "out.txt";
  writePlainFile(path, "before");
  {
    auto file = AtomicFile::create(path);
    ASSERT_TRUE(file.ok());
    ASSERT_TRUE(file->write("after").ok());
    AtomicFile moved = std::move(*file);  // the moved-from one must not remove it
    EXPECT_EQ(listFolder(dir_).size(), 2u);
    AtomicFile other = std::move(moved);
    EXPECT_EQ(listFolder(dir_).size(), 2u);
  }
  EXPECT_EQ(readFile(path), "before");
  EXPECT_EQ(listFolder(dir_), std::vector<std::string>{"out.txt"});
}

TEST_F(IoTest, AtomicFileCommitsAfterCloseStream) {
  const fs::path path = dir_ / "closed.bin";
  auto file = AtomicFile::create(path);
  ASSERT_TRUE(file.ok());
  writePlainFile(file->temporaryPath(), "written by someone else");
  file->closeStream();
  EXPECT_FALSE(file->write("late").ok());
  ASSERT_TRUE(file->commit().ok());
  EXPECT_EQ(readFile(path), "written by someone else");
  EXPECT_EQ(listFolder(dir_), std::vector<std::string>{"closed.bin"});
}

TEST_F(IoTest, WriteFileIfChangedKeepsModificationTimeWhenUnchanged) {
  const fs::path path = dir_ / "config.json";
  auto first = writeFileIfChanged(path, "{}\n");
  ASSERT_TRUE(first.ok()) << first.error().message;
  EXPECT_TRUE(*first);
  // An hour back, so a rewrite would show whatever the clock's resolution.
  const auto old = fs::last_write_time(path) - std::chrono::hours(1);
  fs::last_write_time(path, old);

  auto same = writeFileIfChanged(path, "{}\n");
  ASSERT_TRUE(same.ok());
  EXPECT_FALSE(*same);
  EXPECT_EQ(fs::last_write_time(path), old);

  // Same size, different bytes: must be written.
  auto changed = writeFileIfChanged(path, "[]\n");
  ASSERT_TRUE(changed.ok());
  EXPECT_TRUE(*changed);
  EXPECT_EQ(readFile(path), "[]\n");
  EXPECT_NE(fs::last_write_time(path), old);
  EXPECT_EQ(listFolder(dir_), std::vector<std::string>{"config.json"});
}

TEST_F(IoTest, WriteFileAtomicallyReportsAMissingFolder) {
  const fs::path path = dir_ / "missing" / "x.txt";
  const auto written = writeFileAtomically(path, "x");
  ASSERT_FALSE(written.ok());
  EXPECT_EQ(written.error().kind, ErrorKind::runtime);
  EXPECT_EQ(written.error().message,
            "cannot write '" + path.string() + "': No such file or directory");
  auto changed = writeFileIfChanged(path, "x");
  ASSERT_FALSE(changed.ok());
  EXPECT_EQ(changed.error().message, written.error().message);
}

// ---- parsePoints ------------------------------------------------------------

Result<std::vector<glm::dvec4>> parse(const std::string& text, int dim) {
  std::istringstream in(text);
  return parsePoints(in, dim, "points.txt");
}

TEST(ParsePoints, AcceptsMixedSeparatorsCommentsAndBlankLines) {
  const auto points = parse(
      "# header comment\n"
      "1, 2, 3\n"
      "\n"
      "  \t \n"
      "-0.5\t1e-3 ,4   # trailing comment\n"
      "+7,-8,,9.25\r\n"
      "   # indented comment\n"
      "1e9 -1e9 0",  // the coordinate limit itself; no final newline
      3);
  ASSERT_TRUE(points.ok()) << points.error().message;
  ASSERT_EQ(points->size(), 4u);
  EXPECT_EQ((*points)[0], glm::dvec4(1, 2, 3, 0));
  EXPECT_EQ((*points)[1], glm::dvec4(-0.5, 1e-3, 4, 0));
  EXPECT_EQ((*points)[2], glm::dvec4(7, -8, 9.25, 0));
  EXPECT_EQ((*points)[3], glm::dvec4(1e9, -1e9, 0, 0));
}

TEST(ParsePoints, EachDimensionFillsOnlyItsComponents) {
  for (int dim = 1; dim <= 4; ++dim) {
    std::string line;
    glm::dvec4 want(0.0);
    for (int i = 0; i < dim; ++i) {
      line += std::to_string(i + 1) + ".5 ";
      want[i] = i + 1.5;
    }
    const auto points = parse(line + "\n" + line, dim);
    ASSERT_TRUE(points.ok()) << points.error().message;
    ASSERT_EQ(points->size(), 2u);
    EXPECT_EQ((*points)[0], want) << dim;
    EXPECT_EQ((*points)[1], want) << dim;
  }
  const auto empty = parse("# nothing\n\n", 2);
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty->empty());
}

TEST(ParsePoints, RejectsABadLineWithItsNumberAndReason) {
  struct Case {
    const char* text;
    int dim;
    const char* message;
  };
  const Case cases[] = {
      {"1 2 3\n1 2\n", 3, "points.txt line 2: expected 3 numbers, found 2"},
      {"1 2 3 4\n", 3, "points.txt line 1: expected 3 numbers, found 4"},
      {"\n# c\n1 2\n", 1, "points.txt line 3: expected 1 number, found 2"},
      {"1 abc 3\n", 3, "points.txt line 1: 'abc' is not a number"},
      {"1 2 3\n1.5x 2 3\n", 3, "points.txt line 2: '1.5x' is not a number"},
      {"1 2 0x10\n", 3, "points.txt line 1: '0x10' is not a number"},
      {"1 +-2 3\n", 3, "points.txt line 1: '+-2' is not a number"},
      {"1 - 3\n", 3, "points.txt line 1: '-' is not a number"},
      {"1 nan 3\n", 3, "points.txt line 1: 'nan' is not finite"},
      {"1 2 -inf\n", 3, "points.txt line 1: '-inf' is not finite"},
      {"1 2 infinity\n", 3, "points.txt line 1: 'infinity' is not finite"},
      {"1 2 1e400\n", 3, "points.txt line 1: '1e400' is out of range for a double"},
      // Beyond the documented range every backend would give one value.
      {"1 2 1000000000.5\n", 3, "points.txt line 1: '1000000000.5' is outside +-1e9 lattice units"},
      {"-3e9\n", 1, "points.txt line 1: '-3e9' is outside +-1e9 lattice units"},
      // Odd bytes are shown escaped, never sent to the terminal.
      {"1 \x1b[31m 3\n", 3, "points.txt line 1: '\\x1b[31m' is not a number"},
  };
  for (const Case& c : cases) {
    const auto points = parse(c.text, c.dim);
    ASSERT_FALSE(points.ok()) << c.text;
    EXPECT_EQ(points.error().kind, ErrorKind::usage) << c.text;
    EXPECT_EQ(points.error().message, c.message);
  }
}

// A NUL inside a line is a byte of a token, not the line's end.
TEST(ParsePoints, ANulByteIsShownEscaped) {
  const auto points = parse(std::string("1 2\0x 3\n", 9), 3);
  ASSERT_FALSE(points.ok());
  EXPECT_EQ(points.error().message, "points.txt line 1: '2\\x00x' is not a number");
}

// A long line or token costs bounded memory and a short message.
TEST(ParsePoints, LongLinesAndTokensAreRefusedShortly) {
  const auto line = parse(std::string(5000, '1') + "\n", 1);
  ASSERT_FALSE(line.ok());
  EXPECT_EQ(line.error().message, "points.txt line 1: longer than 4096 characters");
  const auto token = parse(std::string(4000, 'x') + "\n", 1);
  ASSERT_FALSE(token.ok());
  EXPECT_LT(token.error().message.size(), 100u) << token.error().message;
}

TEST(ParsePoints, RejectsADimensionOutsideOneToFour) {
  for (int dim : {0, 5, -1}) {
    const auto points = parse("1\n", dim);
    ASSERT_FALSE(points.ok()) << dim;
    EXPECT_EQ(points.error().kind, ErrorKind::usage);
  }
}

}  // namespace
}  // namespace noisegen::io
