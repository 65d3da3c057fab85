// The two render shaders give the same image, bit for bit: render.comp's runs
// (lavapipe's form) and render_gpu.comp (the form GPUs get,
// run/render_form.h), on lavapipe, for the presets in every dimension and
// split plus the other hashes and a seed, over planes whose runs cross cells
// at every offset, rows that end mid-run, regions and oblique rows.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "bench/matrix.h"
#include "gpu/vulkan_fixture.h"
#include "run/renderer.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

using testing::vulkan;

// The presets in every dimension and split, and corner gradients with the
// hashes no preset uses, one of them seeded.
std::vector<Variant> variantsOfDimension(int dim) {
  std::vector<Variant> out;
  for (const Variant& variant : bench::defaultMatrix()) {
    if (variant.dim == dim) out.push_back(variant);
  }
  for (Hash hash : {Hash::mod289, Hash::pcg}) {
    Variant variant;
    variant.dim = dim;
    variant.hash = hash;
    variant.seed = hash == Hash::pcg ? 7u : 0u;
    out.push_back(variant);
  }
  return out;
}

struct PlaneCase {
  const char* name;
  PlaneParams params;
  int height;
};

std::vector<PlaneCase> planesFor(int dim) {
  const auto plane = [dim](int width, int height, glm::dvec4 origin, double scale, int x, int y) {
    Plane out;
    out.width = width;
    out.height = height;
    out.origin = origin;
    out.scale = scale;
    out.regionX = x;
    out.regionY = y;
    return planeParams(out, dim);
  };
  std::vector<PlaneCase> out = {
      {"render's default plane, width 70", plane(70, 2, {0, 0, 0.5, 0.5}, 1.0 / 64.0, 0, 0), 2},
      {"2.7 pixels per cell, width 37, region", plane(37, 3, {-2.2, 5.1, 0.3, 0.7}, 0.37, 4, 1), 3},
      {"0.6 pixels per cell", plane(21, 2, {-7.9, 3.3, -0.3, 2.7}, 1.7, 0, 0), 2},
  };
  // Rows oblique to the lattice: every pixel gets its own row coefficients.
  PlaneParams oblique = plane(40, 3, {1.3, -0.6, 2.2, -1.1}, 1.0, 0, 0);
  const glm::vec4 along(0.11f, 0.07f, -0.05f, 0.03f);
  const glm::vec4 across(-0.02f, 0.13f, 0.09f, 0.05f);
  for (int axis = 0; axis < dim; ++axis) {
    oblique.stepX[axis] = along[axis];
    oblique.stepY[axis] = across[axis];
  }
  out.push_back({"oblique rows", oblique, 3});
  return out;
}

std::vector<float> renderWith(Renderer& renderer, const PlaneCase& plane) {
  std::vector<float> values;
  const Status status =
      renderer.render(plane.params, plane.height, [&](int, int, std::span<const float> band) {
        values.insert(values.end(), band.begin(), band.end());
        return okStatus();
      });
  EXPECT_TRUE(status.ok()) << status.error().message;
  return values;
}

class RenderForms : public ::testing::TestWithParam<int> {};

TEST_P(RenderForms, GpuFormEqualsRunsBitForBit) {
  const int dim = GetParam();
  for (const Variant& variant : variantsOfDimension(dim)) {
    auto runs = Renderer::create(vulkan(), variant, {}, {}, nullptr, RenderForm::runs);
    ASSERT_TRUE(runs.ok()) << runs.error().message;
    auto gpu = Renderer::create(vulkan(), variant, {}, {}, nullptr, RenderForm::gpu);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    EXPECT_EQ(runs->renderForm(), RenderForm::runs);
    EXPECT_EQ(gpu->renderForm(), RenderForm::gpu);
    for (const PlaneCase& plane : planesFor(dim)) {
      const std::vector<float> a = renderWith(*runs, plane);
      const std::vector<float> b = renderWith(*gpu, plane);
      ASSERT_EQ(a.size(), std::size_t(plane.params.width) * std::size_t(plane.height));
      ASSERT_EQ(a.size(), b.size());
      std::size_t differing = 0;
      for (std::size_t i = 0; i < a.size(); ++i) differing += std::memcmp(&a[i], &b[i], 4) != 0;
      EXPECT_EQ(differing, 0u) << canonicalName(variant) << ", " << plane.name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryDimension, RenderForms, ::testing::Values(1, 2, 3, 4));

TEST(RenderForm, AutomaticPicksRunsForCpuDevicesAndTheGpuFormElsewhere) {
  vk::DeviceInfo device;
  device.type = "cpu";
  EXPECT_EQ(resolveRenderForm(RenderForm::automatic, device), RenderForm::runs);
  for (const char* type : {"discrete-gpu", "integrated-gpu", "virtual-gpu", "other"}) {
    device.type = type;
    EXPECT_EQ(resolveRenderForm(RenderForm::automatic, device), RenderForm::gpu) << type;
    EXPECT_EQ(resolveRenderForm(RenderForm::runs, device), RenderForm::runs);
  }
  // Lavapipe is a CPU device: the default renderer takes the runs.
  auto renderer = Renderer::create(vulkan(), Variant{});
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  EXPECT_EQ(renderer->renderForm(), RenderForm::runs);
}

TEST(RenderForm, NamesRoundTrip) {
  for (RenderForm form : {RenderForm::automatic, RenderForm::runs, RenderForm::gpu})
    EXPECT_EQ(findRenderForm(renderFormName(form)), form);
  EXPECT_FALSE(findRenderForm("pixels"));
}

}  // namespace
}  // namespace noisegen
