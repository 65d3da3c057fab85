#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "variant/registry.h"
#include "variant/registry_tables.h"
#include "variant/sphere_table.h"
#include "variant/variant.h"

namespace noisegen {
namespace {

TEST(Variant, DefaultIsModified3D) {
  const Variant variant;
  EXPECT_EQ(canonicalName(variant), "d3-corner-mod61-quintic-compute");
  auto modified = findNamed(presets(), "modified", "preset", "preset");
  ASSERT_TRUE(modified.ok());
  EXPECT_EQ(variantFromPreset(**modified, 3), variant);
}

TEST(Variant, EveryVariantNameParsesBackExactly) {
  const auto variants = allVariants();
  ASSERT_FALSE(variants.empty());
  std::set<std::string> names;
  for (Variant variant : variants) {
    for (std::uint32_t seed : {0u, 1u, 4294967295u}) {
      variant.seed = seed;
      const std::string name = canonicalName(variant);
      EXPECT_TRUE(names.insert(name).second) << name;
      const auto parsed = parseVariant(name);
      ASSERT_TRUE(parsed.ok()) << name << ": " << parsed.error().message;
      EXPECT_EQ(*parsed, variant) << name;
      EXPECT_EQ(canonicalName(*parsed), name);
    }
  }
}

TEST(Variant, RejectsMalformedNamesWithAReason) {
  for (const char* bad :
       {"", "d3", "d5-corner-mod61-quintic-compute", "d0-corner-mod61-quintic-compute",
        "d03-corner-mod61-quintic-compute", "d3-cube-mod61-quintic-compute",
        "d3-corner-mod62-quintic-compute", "d3-corner-mod61-linear-compute",
        "d3-corner-mod61-quintic-gpu", "d3-corner-mod61-quintic-compute-s0",
        "d3-corner-mod61-quintic-compute-s01", "d3-corner-mod61-quintic-compute-s4294967296",
        "d3-corner-mod61-quintic-compute-x", "d3-corner-mod61-quintic-compute-s1-s2",
        "d3-corner-mod61-quintic-compute-s-1"}) {
    const auto parsed = parseVariant(bad);
    ASSERT_FALSE(parsed.ok()) << bad;
    EXPECT_EQ(parsed.error().kind, ErrorKind::usage);
    EXPECT_NE(parsed.error().message.find("{spec}"), std::string::npos) << parsed.error().message;
  }
}

TEST(Variant, UnsupportedSplitsSayWhy) {
  Variant variant;
  variant.split = Split::factorized;
  variant.hash = Hash::pcg;
  const auto status = validate(variant);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("nested"), std::string::npos);
  variant.hash = Hash::perm;
  variant.split = Split::texture;
  EXPECT_EQ(validate(variant).error().message, "{split} texture: applies to dim 1 to 2 (got 3)");
}

TEST(Registry, EnumeratesEveryComputeCombination) {
  std::size_t compute[4] = {0, 0, 0, 0};
  for (const Variant& variant : allVariants()) {
    compute[static_cast<int>(variant.family)] += variant.split == Split::compute;
  }
  // Gradient noise: every dim, gradient set of the seed's matrix, hash, fade.
  EXPECT_EQ(compute[0],
            4u * info(Family::gradient).gradients.size() * hashes().size() * fades().size());
  // Value noise: every dim, hash and fade; no gradients.
  EXPECT_EQ(compute[1], 4u * hashes().size() * fades().size());
  // Simplex noise: each gradient set over its dims, with every hash or its
  // one hash; no fades.
  std::size_t simplex = 0;
  for (const FamilyGradient& g : info(Family::simplex).gradients) {
    simplex += std::size_t(g.maxDim - g.minDim + 1) * (g.onlyHash ? 1u : hashes().size());
  }
  EXPECT_EQ(compute[2], simplex);
  // Cellular noise: each point set over its dims, with every hash that can
  // place a point (or its one hash); no fades; the default feature and metric.
  std::size_t takes = 0;
  for (const HashInfo& hash : hashes()) takes += cellularTakes(hash);
  std::size_t cellular = 0;
  for (const FamilyGradient& g : info(Family::cellular).gradients) {
    cellular += std::size_t(g.maxDim - g.minDim + 1) * (g.onlyHash ? 1u : takes);
  }
  EXPECT_EQ(compute[3], cellular);
  EXPECT_EQ(cellular, 14u);
}

TEST(Registry, PresetsMatchThePaperFigure) {
  ASSERT_EQ(presets().size(), 8u);
  ASSERT_EQ(paperPresets().size(), 4u);
  for (const Preset* preset : paperPresets()) EXPECT_EQ(preset->family, Family::gradient);
  EXPECT_EQ((*findNamed(presets(), "simplex", "preset", "preset"))->family, Family::simplex);
  EXPECT_EQ((*findNamed(presets(), "ashima", "preset", "preset"))->hash, Hash::mod289);
  EXPECT_EQ((*findNamed(presets(), "worley", "preset", "preset"))->hash, Hash::pcg4d);
  EXPECT_EQ((*findNamed(presets(), "ashima-cellular", "preset", "preset"))->family,
            Family::cellular);
  EXPECT_EQ((*findNamed(presets(), "original", "preset", "preset"))->gradient, Gradient::sphere);
  EXPECT_EQ((*findNamed(presets(), "original", "preset", "preset"))->fade, Fade::cubic);
  EXPECT_EQ((*findNamed(presets(), "improved", "preset", "preset"))->gradient, Gradient::edge);
  EXPECT_EQ((*findNamed(presets(), "corner", "preset", "preset"))->hash, Hash::perm);
  EXPECT_EQ((*findNamed(presets(), "modified", "preset", "preset"))->hash, Hash::mod61);
  EXPECT_FALSE(findNamed(presets(), "nope", "preset", "preset").ok());
}

// Pins the generated sphere table: a change to the procedure changes these.
TEST(SphereTable, IsPinnedAndWellFormed) {
  for (int dim = 1; dim <= 4; ++dim) {
    const auto& table = sphereGradients(dim);
    double checksum = 0;
    for (std::size_t i = 0; i < table.size(); ++i) {
      const glm::vec4 g = table[i];
      double lengthSquared = 0;
      for (int c = 0; c < 4; ++c) {
        if (c >= dim) {
          EXPECT_EQ(g[c], 0.0f);
        }
        lengthSquared += double(g[c]) * g[c];
        checksum += double(g[c]) * double(i + 1) * (c + 1);
      }
      if (dim == 1) {
        EXPECT_GE(g.x, -1.0f);
        EXPECT_LT(g.x, 1.0f);
      } else {
        EXPECT_NEAR(lengthSquared, 1.0, 1e-6);
      }
    }
    RecordProperty("checksum" + std::to_string(dim), std::to_string(checksum));
    static const double kPinned[4] = {855.19753868388943, 597.804428268224, -12134.686524571851,
                                      5034.5390849513933};
    EXPECT_DOUBLE_EQ(checksum, kPinned[dim - 1]) << "dim " << dim;
  }
}

// docs/variants.md's "Axes at a glance" is the registry's own text.
TEST(Registry, DocsTablesAreTheRegistrys) {
  std::ifstream in(std::string(NOISEGEN_SOURCE_DIR) + "/docs/variants.md");
  ASSERT_TRUE(in) << "docs/variants.md";
  std::ostringstream page;
  page << in.rdbuf();
  const std::string text = page.str();
  const std::string begin = "<!-- registry tables: begin -->\n";
  const std::size_t start = text.find(begin);
  const std::size_t end = text.find("<!-- registry tables: end -->");
  ASSERT_NE(start, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(text.substr(start + begin.size(), end - start - begin.size()), registryMarkdown())
      << "run ./scripts/update-docs-tables";
}

}  // namespace
}  // namespace noisegen
