// A KTX2 volume as an engine uses it (issue 17, item 1): `render --size
// WxHxD -o v.ktx2` is read back by the small parser below (the header and
// level index of the KTX 2.0 specification), uploaded to a Vulkan 3D image
// in the file's own format and sampled on lavapipe at texel centres with
// nearest filtering; every texel equals the CPU reference (what
// `noisegen eval --backend cpu` prints) at its lattice point.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <Imath/half.h>

#include "compile/compile.h"
#include "ref/reference.h"
#include "ref/shaped.h"
#include "request/render_request.h"
#include "run/render_job.h"
#include "vk/buffer.h"
#include "vk/compute.h"
#include "vk/image.h"
#include "vulkan_fixture.h"

namespace noisegen {
namespace {

namespace fs = std::filesystem;
using testing::vulkan;

struct Ktx2 {
  std::uint32_t vkFormat = 0, width = 0, height = 0, depth = 0;
  std::string level;  // the bytes of level 0
};

std::uint64_t little(const std::string& bytes, std::size_t at, int size) {
  std::uint64_t v = 0;
  for (int i = size - 1; i >= 0; --i) {
    v = (v << 8) | static_cast<unsigned char>(bytes[at + std::size_t(i)]);
  }
  return v;
}

Ktx2 readKtx2(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Ktx2 out;
  EXPECT_GE(bytes.size(), 104u);
  if (bytes.size() < 104) return out;
  EXPECT_EQ(bytes.compare(0, 12, "\xABKTX 20\xBB\r\n\x1A\n"), 0);
  out.vkFormat = static_cast<std::uint32_t>(little(bytes, 12, 4));
  out.width = static_cast<std::uint32_t>(little(bytes, 20, 4));
  out.height = static_cast<std::uint32_t>(little(bytes, 24, 4));
  out.depth = static_cast<std::uint32_t>(little(bytes, 28, 4));
  EXPECT_EQ(little(bytes, 36, 4), 1u);  // faces
  EXPECT_EQ(little(bytes, 40, 4), 1u);  // levels
  const std::uint64_t offset = little(bytes, 80, 8), length = little(bytes, 88, 8);
  EXPECT_EQ(offset + length, bytes.size());
  if (offset + length <= bytes.size()) out.level = bytes.substr(offset, length);
  return out;
}

class VolumeTexture : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "noisegen-volume-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    folder_ = pattern;
  }
  void TearDown() override { fs::remove_all(folder_); }

  // Renders `name` with the flags, reads it, samples it on the GPU and
  // returns the largest difference from the reference.
  double sampleAgainstReference(const std::vector<std::pair<std::string, std::string>>& flags,
                                VkFormat format) {
    Fields fields(Command::render);
    for (const auto& [name, text] : flags) fields.add(name, text);
    const fs::path path = folder_ / "v.ktx2";
    fields.add("output", path.string());
    auto request = renderRequestFromFields(fields);
    EXPECT_TRUE(request.ok()) << (request.ok() ? "" : request.error().message);
    if (!request.ok()) return 1e9;
    auto report = renderToFiles(*request);
    EXPECT_TRUE(report.ok()) << (report.ok() ? "" : report.error().message);
    if (!report.ok()) return 1e9;
    const Ktx2 ktx = readKtx2(path);
    EXPECT_EQ(ktx.vkFormat, std::uint32_t(format));
    const Plane& plane = request->plane;
    EXPECT_EQ(ktx.width, std::uint32_t(plane.width));
    EXPECT_EQ(ktx.height, std::uint32_t(plane.height));
    EXPECT_EQ(ktx.depth, std::uint32_t(plane.depth));
    const std::uint32_t texels = ktx.width * ktx.height * ktx.depth;

    auto staging = vk::Buffer::create(vulkan(), ktx.level.size(), "ktx2 level",
                                      VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    auto image =
        vk::SampledImage::create(vulkan(), ktx.width, ktx.height, format, "ktx2 volume", ktx.depth);
    auto sampler = vk::Sampler::create(vulkan(), VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_REPEAT);
    auto values = vk::Buffer::create(vulkan(), texels * 4, "sampled values");
    EXPECT_TRUE(staging.ok() && image.ok() && sampler.ok() && values.ok());
    if (!staging.ok() || !image.ok() || !sampler.ok() || !values.ok()) return 1e9;
    std::memcpy(staging->data(), ktx.level.data(), ktx.level.size());
    EXPECT_TRUE(staging->flush().ok());
    EXPECT_TRUE(image->upload(vulkan(), *staging, ktx.width, 0, ktx.height).ok());

    const std::string shader =
        "#version 450\n"
        "layout(local_size_x = 64) in;\n"
        "layout(set = 0, binding = 0) uniform sampler3D volume;\n"
        "layout(std430, set = 0, binding = 1) buffer Values { float values[]; };\n"
        "void main() {\n"
        "  ivec3 size = textureSize(volume, 0);\n"
        "  uint i = gl_GlobalInvocationID.x;\n"
        "  if (i >= uint(size.x * size.y * size.z)) return;\n"
        "  ivec3 t = ivec3(int(i) % size.x, (int(i) / size.x) % size.y, int(i) / (size.x * "
        "size.y));\n"
        "  values[i] = texture(volume, (vec3(t) + 0.5) / vec3(size)).r;\n"
        "}\n";
    auto spirv = compileCompute(shader, "sample volume");
    EXPECT_TRUE(spirv.ok()) << (spirv.ok() ? "" : spirv.error().message);
    if (!spirv.ok()) return 1e9;
    const std::array<VkDescriptorType, 2> types{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                                VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
    auto kernel = vk::ComputeKernel::create(vulkan(), *spirv, types, 0);
    auto dispatcher = vk::Dispatcher::create(vulkan());
    EXPECT_TRUE(kernel.ok() && dispatcher.ok());
    if (!kernel.ok() || !dispatcher.ok()) return 1e9;
    kernel->bindImage(0, image->view(), sampler->handle());
    kernel->bindBuffer(1, *values);
    EXPECT_TRUE(dispatcher->run(*kernel, (texels + 63) / 64, 1, {}).ok());
    EXPECT_TRUE(values->invalidate().ok());
    const auto* got = static_cast<const float*>(values->data());

    double worst = 0;
    for (std::uint32_t k = 0; k < ktx.depth; ++k) {
      const PlaneParams params = sliceParams(plane, request->variant.dim, int(k));
      for (std::uint32_t j = 0; j < ktx.height; ++j) {
        for (std::uint32_t i = 0; i < ktx.width; ++i) {
          const ref::LatticePoint point = samplePoint(params, int(i), int(j));
          double want = ref::sample(request->variant, point).channels[0];
          if (format == VK_FORMAT_R16_SFLOAT) want = double(float(Imath::half(float(want))));
          const double v = got[(k * ktx.height + j) * ktx.width + i];
          worst = std::max(worst, std::abs(v - want));
        }
      }
    }
    return worst;
  }

  fs::path folder_;
};

TEST_F(VolumeTexture, Float32VolumeSamplesAsTheReference) {
  const double worst = sampleAgainstReference({{"dim", "3"},
                                               {"fractal", "fbm"},
                                               {"size", "16x8x6"},
                                               {"origin", "0.125,0.375,0.0625"},
                                               {"scale", "0.25"}},
                                              VK_FORMAT_R32_SFLOAT);
  std::printf("[ ktx2     ] R32_SFLOAT volume sampled vs the reference: %.2e\n", worst);
  EXPECT_LT(worst, 2e-5);
}

TEST_F(VolumeTexture, HalfTileableVolumeSamplesAsTheReference) {
  // Half rounding of a value near the reference's is within one half ulp
  // (2^-11 relative), plus the float render's own error.
  const double worst = sampleAgainstReference(
      {{"dim", "4"}, {"period", "2"}, {"size", "8x8x8"}, {"tile", ""}, {"half", ""}},
      VK_FORMAT_R16_SFLOAT);
  std::printf("[ ktx2     ] R16_SFLOAT volume sampled vs the reference: %.2e\n", worst);
  EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace noisegen
