// noisegen bench: statistics, table/JSON/CSV output, the matrix from the
// registry, and small real runs on lavapipe (a registry variant, a custom GLSL
// function, CPU peers) at 64x64.
#include <gtest/gtest.h>

#include <stb/stb_perlin.h>  // declarations only: bench/cpu_peers.cpp holds the code
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bench/cpu_peers.h"
#include "bench/gpu_bench.h"
#include "bench/matrix.h"
#include "bench/report.h"
#include "gpu/vulkan_fixture.h"
#include "variant/registry.h"

namespace noisegen::bench {
namespace {

using noisegen::testing::vulkan;

BenchOptions tinyOptions() {
  BenchOptions options;
  options.width = 64;
  options.height = 64;
  options.warmup = 1;
  options.repeat = 2;
  return options;
}

Report sampleReport() {
  Report report;
  report.noisegenVersion = "9.9.9";
  report.deviceName = "llvmpipe (LLVM 15.0.6, 256 bits)";
  report.driverName = "llvmpipe";
  report.driverInfo = "Mesa 22.3.6 (LLVM 15.0.6)";
  report.deviceType = "cpu";
  report.apiVersion = "1.3.230";
  report.lpNumThreads = 2;
  report.hardwareThreads = 2;
  report.loadAverage = 0.25;
  report.width = 100;
  report.height = 10;
  report.warmup = 1;
  report.repeat = 3;
  Row gpu;
  gpu.name = "d3-corner-mod61-quintic-compute";
  gpu.generateCompileMs = 1.25;
  gpu.pipelineMs = 3.5;
  gpu.runMs = {2.0, 1.0, 4.0};
  summarizeRow(gpu, 1000.0);
  Row cpu;
  cpu.name = "cpu:stb_perlin_noise3 (1 thread)";
  cpu.backend = Backend::cpu;
  cpu.threads = 1;
  cpu.timer = "wall";
  cpu.runMs = {10.0, 10.0, 10.0};
  cpu.checksum = 1.5;
  summarizeRow(cpu, 1000.0);
  report.rows = {gpu, cpu};
  return report;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(BenchStats, MedianMinMaxOfKnownLists) {
  const std::vector<double> odd = {3, 1, 2};
  const Stats a = summarize(odd);
  EXPECT_EQ(a.median, 2);
  EXPECT_EQ(a.min, 1);
  EXPECT_EQ(a.max, 3);
  const std::vector<double> even = {4, 1, 3, 2};
  EXPECT_EQ(summarize(even).median, 2.5);
  const std::vector<double> one = {7};
  EXPECT_EQ(summarize(one).median, 7);
  const Stats empty = summarize(std::vector<double>{});
  EXPECT_EQ(empty.median, 0);
  EXPECT_EQ(empty.max, 0);
}

TEST(BenchStats, SamplesPerSecondFromRunTimes) {
  Row row;
  row.runMs = {2.0, 1.0, 4.0};
  summarizeRow(row, 1000.0);
  EXPECT_EQ(row.timeMs.median, 2.0);
  EXPECT_DOUBLE_EQ(row.samplesPerSecond.median, 500000.0);  // 1000 samples in 2 ms
  EXPECT_DOUBLE_EQ(row.samplesPerSecond.min, 250000.0);     // the slowest run
  EXPECT_DOUBLE_EQ(row.samplesPerSecond.max, 1000000.0);    // the fastest run
}

TEST(BenchStats, SamplesPerCpuSecondFromCpuTimes) {
  Row row;
  row.runMs = {1.0, 1.0, 1.0};
  row.cpuRunMs = {4.0, 2.0, 3.0};
  summarizeRow(row, 1000.0);
  EXPECT_EQ(row.cpuMs.median, 3.0);
  EXPECT_EQ(row.cpuMs.min, 2.0);
  EXPECT_DOUBLE_EQ(row.samplesPerCpuSecond.median, 1000.0 / 3e-3);
  EXPECT_DOUBLE_EQ(row.samplesPerCpuSecond.max, 500000.0);
}

TEST(BenchReport, TableIsAlignedAndNamesTheMachine) {
  const std::string table = formatTable(sampleReport());
  EXPECT_NE(table.find("noisegen 9.9.9"), std::string::npos);
  EXPECT_NE(table.find("llvmpipe (LLVM 15.0.6, 256 bits)"), std::string::npos);
  EXPECT_NE(table.find("Mesa 22.3.6 (LLVM 15.0.6)"), std::string::npos);
  EXPECT_NE(table.find("LP_NUM_THREADS 2"), std::string::npos);
  EXPECT_NE(table.find("100x10"), std::string::npos);
  const auto all = lines(table);
  const auto header = std::find_if(all.begin(), all.end(),
                                   [](const std::string& l) { return l.rfind("variant", 0) == 0; });
  ASSERT_NE(header, all.end());
  ASSERT_GE(all.end() - header, 3);
  const std::string& gpu = header[1];
  const std::string& cpu = header[2];
  EXPECT_EQ(gpu.rfind("d3-corner-mod61-quintic-compute", 0), 0u);
  EXPECT_EQ(cpu.rfind("cpu:stb_perlin_noise3 (1 thread)", 0), 0u);
  // Right-aligned numeric columns: the three lines end at the same column.
  EXPECT_EQ(header->size(), gpu.size());
  EXPECT_EQ(header->size(), cpu.size());
  // Median 0.5 M samples/s, min 0.25 (shown 0.2 or 0.3), max 1.0.
  EXPECT_NE(gpu.find(" 0.5 "), std::string::npos) << gpu;
  EXPECT_NE(gpu.find("1.0"), std::string::npos) << gpu;
  EXPECT_NE(gpu.find("1.2"), std::string::npos) << gpu;  // build ms 1.25
  EXPECT_NE(cpu.find(" - "), std::string::npos) << cpu;  // no build time for CPU rows
}

TEST(BenchReport, JsonHasTheSchemaFields) {
  const auto json = nlohmann::json::parse(toJson(sampleReport()));
  EXPECT_EQ(json.at("noisegen_version"), "9.9.9");
  for (const char* key : {"name", "driver_name", "driver_info", "type", "api_version"}) {
    EXPECT_TRUE(json.at("device").contains(key)) << key;
  }
  EXPECT_EQ(json.at("host").at("hardware_threads"), 2);
  EXPECT_EQ(json.at("host").at("lp_num_threads"), 2);
  EXPECT_EQ(json.at("host").at("load_average"), 0.25);
  EXPECT_EQ(json.at("size").at("width"), 100);
  EXPECT_EQ(json.at("size").at("height"), 10);
  EXPECT_EQ(json.at("warmup"), 1);
  EXPECT_EQ(json.at("repeat"), 3);
  EXPECT_FALSE(json.at("interleave").get<bool>());
  EXPECT_FALSE(json.at("optimize").get<bool>());
  ASSERT_EQ(json.at("rows").size(), 2u);
  const auto& row = json.at("rows")[0];
  for (const char* key : {"name", "backend", "dim", "threads", "timer", "generate_compile_ms",
                          "pipeline_ms", "time_ms", "samples_per_second", "checksum"}) {
    EXPECT_TRUE(row.contains(key)) << key;
  }
  EXPECT_EQ(row.at("backend"), "gpu");
  EXPECT_EQ(row.at("time_ms").at("runs").size(), 3u);
  EXPECT_DOUBLE_EQ(row.at("samples_per_second").at("median").get<double>(), 500000.0);
  EXPECT_TRUE(row.at("checksum").is_null());
  EXPECT_EQ(json.at("rows")[1].at("backend"), "cpu");
  EXPECT_EQ(json.at("rows")[1].at("checksum"), 1.5);
  Report unset = sampleReport();
  unset.lpNumThreads.reset();
  EXPECT_TRUE(nlohmann::json::parse(toJson(unset)).at("host").at("lp_num_threads").is_null());
}

TEST(BenchReport, CsvQuotesFieldsAndRepeatsTheMachine) {
  const auto all = lines(toCsv(sampleReport()));
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].rfind("noisegen_version,device,", 0), 0u);
  EXPECT_NE(all[0].find("samples_per_second_median"), std::string::npos);
  for (std::size_t i = 1; i < all.size(); ++i) {
    EXPECT_EQ(all[i].rfind("9.9.9,\"llvmpipe (LLVM 15.0.6, 256 bits)\",llvmpipe,", 0), 0u)
        << all[i];
  }
  EXPECT_NE(all[1].find(",500000,"), std::string::npos) << all[1];
  EXPECT_EQ(all[0].substr(all[0].size() - 11), ",interleave");
  EXPECT_EQ(all[1].back(), '0');
  Report interleaved = sampleReport();
  interleaved.interleave = true;
  EXPECT_EQ(lines(toCsv(interleaved))[1].back(), '1');
  EXPECT_NE(formatTable(interleaved).find("interleaved"), std::string::npos);
  EXPECT_EQ(formatTable(sampleReport()).find("interleaved"), std::string::npos);
  EXPECT_TRUE(nlohmann::json::parse(toJson(interleaved)).at("interleave").get<bool>());
}

TEST(BenchMatrix, DefaultIsEveryPresetDimAndSplitThatValidates) {
  const std::vector<Variant> matrix = defaultMatrix();
  // Every family is in the default set: through a preset, or (value noise)
  // as the default variant in that family.
  for (const FamilyInfo& family : families()) {
    EXPECT_TRUE(std::any_of(matrix.begin(), matrix.end(), [&](const Variant& v) {
      return v.family == family.value;
    })) << family.name;
  }
  std::vector<Variant> candidates;
  for (const Preset& preset : presets()) {
    for (int dim = kMinDim; dim <= kMaxDim; ++dim)
      candidates.push_back(variantFromPreset(preset, dim));
  }
  ASSERT_EQ(familiesWithoutPreset().size(), 1u);  // value noise
  EXPECT_EQ(familiesWithoutPreset()[0].family, Family::value);
  for (Variant variant : familiesWithoutPreset()) {
    for (int dim = kMinDim; dim <= kMaxDim; ++dim) {
      variant.dim = dim;
      candidates.push_back(variant);
    }
  }
  std::size_t expected = 0;
  for (const Variant& candidate : candidates) {
    for (const SplitInfo& split : splits()) {
      Variant variant = candidate;
      variant.split = split.value;
      const bool inMatrix = std::find(matrix.begin(), matrix.end(), variant) != matrix.end();
      EXPECT_EQ(inMatrix, validate(variant).ok()) << canonicalName(variant);
      expected += validate(variant).ok() ? 1 : 0;
    }
  }
  EXPECT_EQ(matrix.size(), expected);
  EXPECT_GE(matrix.size(), presets().size() * 4);  // split compute is always valid
  for (const Variant& variant : matrix)
    EXPECT_TRUE(validate(variant).ok()) << canonicalName(variant);
  const Variant defaultVariant;
  EXPECT_NE(std::find(matrix.begin(), matrix.end(), defaultVariant), matrix.end());
}

TEST(BenchMatrix, ParsesNamesAndRefusesBadEntries) {
  auto variants = parseMatrix(
      R"(["d3-corner-mod61-quintic-compute", "d2-edge-perm-quintic-compute"])", "--matrix m.json");
  ASSERT_TRUE(variants.ok()) << variants.error().message;
  ASSERT_EQ(variants->size(), 2u);
  EXPECT_EQ((*variants)[1].dim, 2);
  EXPECT_EQ((*variants)[1].gradient, Gradient::edge);

  const auto refused = [](std::string_view json, std::string_view needle) {
    auto result = parseMatrix(json, "--matrix m.json");
    ASSERT_FALSE(result.ok()) << json;
    EXPECT_EQ(result.error().kind, ErrorKind::usage);
    EXPECT_EQ(result.error().message.rfind("--matrix m.json: ", 0), 0u) << result.error().message;
    EXPECT_NE(result.error().message.find(needle), std::string::npos) << result.error().message;
  };
  refused("[1, 2", "not valid JSON");
  refused(R"({"a": 1})", "array");
  refused("[]", "empty");
  refused("[3]", "entry 0 is not a string");
  refused(R"(["d3-corner-mod61-quintic-compute", "d9-corner"])", "entry 1 'd9-corner'");
  // A well-formed name whose combination validate() refuses.
  Variant refusedVariant;
  refusedVariant.split = Split::factorized;
  refusedVariant.hash = Hash::pcg;
  ASSERT_FALSE(validate(refusedVariant).ok());
  refused("[\"" + canonicalName(refusedVariant) + "\"]", "entry 0");
  EXPECT_FALSE(readMatrixFile("/nonexistent/matrix.json").ok());
}

TEST(BenchGpu, TinyRunOfTheDefaultVariantOnLavapipe) {
  auto row = benchVariant(vulkan(), Variant{}, tinyOptions());
  ASSERT_TRUE(row.ok()) << row.error().message;
  EXPECT_EQ(row->name, "d3-corner-mod61-quintic-compute");
  EXPECT_EQ(row->backend, Backend::gpu);
  EXPECT_EQ(row->timer, "timestamps");
  ASSERT_EQ(row->runMs.size(), 2u);
  for (double ms : row->runMs) EXPECT_GT(ms, 0.0);
  EXPECT_GT(row->timeMs.median, 0.0);
  EXPECT_GT(row->samplesPerSecond.min, 0.0);
  EXPECT_GE(row->samplesPerSecond.max, row->samplesPerSecond.median);
  EXPECT_GT(row->generateCompileMs, 0.0);
  // CPU time per repeat (lavapipe's threads run in this process); the
  // kernel may account it in ticks, so a tiny render can read 0.
  ASSERT_EQ(row->cpuRunMs.size(), 2u);
  for (double ms : row->cpuRunMs) EXPECT_GE(ms, 0.0);
  ASSERT_TRUE(row->checksum.has_value());
  EXPECT_TRUE(std::isfinite(*row->checksum));

  // The CPU reference peer samples the same grid: same image, up to float rounding.
  const auto peer = std::find_if(cpuPeers().begin(), cpuPeers().end(), [](const CpuPeer& p) {
    return p.name == "noisegen-ref modified";
  });
  ASSERT_NE(peer, cpuPeers().end());
  auto cpu = benchCpuPeer(*peer, 1, tinyOptions());
  ASSERT_TRUE(cpu.ok());
  EXPECT_NEAR(*cpu->checksum, *row->checksum, 1e-3);
}

// Interleaved, every row gets its repeats and the same picture as alone: the
// rows in the order given, a custom function and a CPU peer among them.
TEST(BenchGpu, InterleavedRowsKeepTheirOrderRunsAndPictures) {
  const Variant plain = *parseVariant("d3-corner-mod61-quintic-compute");
  const Variant fbm = *parseVariant("d2-corner-mod61-quintic-compute-fbm-o3-l2-g0.5");
  BenchOptions options = tinyOptions();
  options.repeat = 3;
  options.interleave = true;
  std::vector<TimedRow> rows;
  for (const Variant& variant : {plain, fbm}) {
    auto timed = prepareVariant(vulkan(), variant, options);
    ASSERT_TRUE(timed.ok()) << timed.error().message;
    EXPECT_TRUE(timed->row.runMs.empty());  // built, not yet run
    rows.push_back(std::move(*timed));
  }
  const CustomFunction wave{"float wave(vec3 p) { return sin(p.x) * cos(p.y) * sin(p.z); }\n",
                            "tests/wave.glsl", "wave", 3};
  auto custom = prepareCustom(vulkan(), wave, options);
  ASSERT_TRUE(custom.ok()) << custom.error().message;
  rows.push_back(std::move(*custom));
  const CpuPeer& peer = cpuPeers().front();
  auto cpu = prepareCpuPeer(peer, 2, options);
  ASSERT_TRUE(cpu.ok()) << cpu.error().message;
  rows.push_back(std::move(*cpu));

  auto timed = timeInterleaved(std::move(rows), options);
  ASSERT_TRUE(timed.ok()) << timed.error().message;
  ASSERT_EQ(timed->size(), 4u);
  EXPECT_EQ((*timed)[0].name, canonicalName(plain));
  EXPECT_EQ((*timed)[1].name, canonicalName(fbm));
  EXPECT_EQ((*timed)[2].name, "custom:wave");
  EXPECT_EQ((*timed)[3].name, "cpu:" + std::string(peer.name) + " (2 threads)");
  for (const Row& row : *timed) {
    ASSERT_EQ(row.runMs.size(), 3u) << row.name;
    ASSERT_EQ(row.cpuRunMs.size(), 3u) << row.name;
    for (double ms : row.runMs) EXPECT_GT(ms, 0.0) << row.name;
    EXPECT_GT(row.samplesPerSecond.median, 0.0) << row.name;
    ASSERT_TRUE(row.checksum.has_value()) << row.name;
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ((*timed)[i].backend, Backend::gpu);
    EXPECT_GT((*timed)[i].pipelineMs, 0.0) << (*timed)[i].name;
  }
  EXPECT_EQ((*timed)[3].backend, Backend::cpu);
  options.interleave = false;
  for (int i = 0; i < 2; ++i) {
    auto alone = benchVariant(vulkan(), i == 0 ? plain : fbm, options);
    ASSERT_TRUE(alone.ok()) << alone.error().message;
    EXPECT_EQ(*alone->checksum, *(*timed)[i].checksum) << alone->name;
  }
  auto waveAlone = benchCustom(vulkan(), wave, options);
  ASSERT_TRUE(waveAlone.ok()) << waveAlone.error().message;
  EXPECT_EQ(*waveAlone->checksum, *(*timed)[2].checksum);
  auto peerAlone = benchCpuPeer(peer, 2, options);
  ASSERT_TRUE(peerAlone.ok()) << peerAlone.error().message;
  EXPECT_EQ(*peerAlone->checksum, *(*timed)[3].checksum);
}

constexpr const char* kWave =
    "#version 450\n"
    "// A trivial stand-in for someone's noise.\n"
    "float wave(vec3 p) { return sin(p.x) * cos(p.y) * sin(p.z); }\n";

TEST(BenchGpu, CustomGlslFunctionIsTimedOnTheSameGrid) {
  const CustomFunction function{kWave, "tests/wave.glsl", "wave", 3};
  auto glsl = generateCustomGlsl(function);
  ASSERT_TRUE(glsl.ok());
  EXPECT_EQ(glsl->rfind("#version 450\n", 0), 0u);
  EXPECT_NE(glsl->find("// #version 450"), std::string::npos);  // the user's line, disabled
  EXPECT_NE(glsl->find("float ng_custom(vec4 p) { return wave(p.xyz); }"), std::string::npos);

  auto row = benchCustom(vulkan(), function, tinyOptions());
  ASSERT_TRUE(row.ok()) << row.error().message;
  EXPECT_EQ(row->name, "custom:wave");
  EXPECT_EQ(row->dim, 3);
  ASSERT_EQ(row->runMs.size(), 2u);
  for (double ms : row->runMs) EXPECT_GT(ms, 0.0);
  EXPECT_GT(row->samplesPerSecond.median, 0.0);
  // Pixel (i, j) is at (i / 64, j / 64, 0.5), as for the registry variants.
  double expected = 0;
  for (int j = 0; j < 64; ++j) {
    for (int i = 0; i < 64; ++i)
      expected += std::sin(i / 64.0) * std::cos(j / 64.0) * std::sin(0.5);
  }
  ASSERT_TRUE(row->checksum.has_value());
  EXPECT_NEAR(*row->checksum, expected, 1e-2 + 1e-4 * std::abs(expected));
}

TEST(BenchGpu, CustomOneDimensionalFunctionTakesAFloat) {
  const CustomFunction function{"float ramp(float x) { return fract(x); }\n", "ramp.glsl", "ramp",
                                1};
  auto row = benchCustom(vulkan(), function, tinyOptions());
  ASSERT_TRUE(row.ok()) << row.error().message;
  double expected = 0;
  for (int i = 0; i < 64; ++i) expected += 64 * (i / 64.0);
  EXPECT_NEAR(*row->checksum, expected, 1e-3);
}

TEST(BenchGpu, CustomErrorsNameTheOptionOrTheFile) {
  auto badEntry = generateCustomGlsl({kWave, "w.glsl", "not a name", 3});
  ASSERT_FALSE(badEntry.ok());
  EXPECT_EQ(badEntry.error().kind, ErrorKind::usage);
  EXPECT_EQ(badEntry.error().message.rfind("{entry}", 0), 0u);
  EXPECT_FALSE(generateCustomGlsl({kWave, "w.glsl", "main", 3}).ok());
  auto badDim = generateCustomGlsl({kWave, "w.glsl", "wave", 5});
  ASSERT_FALSE(badDim.ok());
  EXPECT_EQ(badDim.error().message.rfind("{dim} 5", 0), 0u);

  auto broken = benchCustom(
      vulkan(), {"float broken(vec3 p) {\n  return nope;\n}\n", "broken.glsl", "broken", 3},
      tinyOptions());
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.error().message.find("broken.glsl:2"), std::string::npos)
      << broken.error().message;
  auto missing = benchCustom(vulkan(), {kWave, "w.glsl", "absent", 3}, tinyOptions());
  ASSERT_FALSE(missing.ok());
}

TEST(BenchCpu, EveryPeerRunsWithAFiniteChecksumOnAnyThreadCount) {
  ASSERT_GE(cpuPeers().size(), 4u);  // the reference twice and GLM twice at least
  for (const CpuPeer& peer : cpuPeers()) {
    auto one = benchCpuPeer(peer, 1, tinyOptions());
    ASSERT_TRUE(one.ok()) << peer.name;
    EXPECT_EQ(one->name, "cpu:" + std::string(peer.name) + " (1 thread)");
    EXPECT_EQ(one->backend, Backend::cpu);
    ASSERT_EQ(one->runMs.size(), 2u);
    EXPECT_GT(one->samplesPerSecond.median, 0.0) << peer.name;
    ASSERT_TRUE(one->checksum.has_value());
    EXPECT_TRUE(std::isfinite(*one->checksum)) << peer.name;
    EXPECT_NE(*one->checksum, 0.0) << peer.name;
    // Threads split the rows of one image: the image, and so its sum, is the same.
    auto three = benchCpuPeer(peer, 3, tinyOptions());
    ASSERT_TRUE(three.ok());
    EXPECT_EQ(three->name, "cpu:" + std::string(peer.name) + " (3 threads)");
    EXPECT_EQ(*three->checksum, *one->checksum) << peer.name;
  }
  EXPECT_FALSE(benchCpuPeer(cpuPeers()[0], 0, tinyOptions()).ok());
}

// The fractal peers are stb's sums as its header describes them: octave i at
// frequency 2^i, amplitude 0.5^i, seeded with i; turbulence sums |noise|;
// ridge squares (offset - |noise|), starts at amplitude 0.5 and weights each
// octave by the previous.
TEST(BenchCpu, StbFractalPeersAreStbsSums) {
  const auto find = [](std::string_view name) {
    return std::find_if(cpuPeers().begin(), cpuPeers().end(),
                        [&](const CpuPeer& p) { return p.name == name; });
  };
  const auto fbm = find("stb_perlin_fbm_noise3");
  const auto turbulence = find("stb_perlin_turbulence_noise3");
  const auto ridge = find("stb_perlin_ridge_noise3");
  ASSERT_NE(fbm, cpuPeers().end());
  ASSERT_NE(turbulence, cpuPeers().end());
  ASSERT_NE(ridge, cpuPeers().end());
  const Plane plane = benchPlane(tinyOptions());
  std::vector<float> fbmImage(64 * 64), turbulenceImage(64 * 64), ridgeImage(64 * 64);
  fbm->fillRows(plane, 0, 64, fbmImage.data());
  turbulence->fillRows(plane, 0, 64, turbulenceImage.data());
  ridge->fillRows(plane, 0, 64, ridgeImage.data());
  for (int j = 0; j < 64; j += 7) {
    for (int i = 0; i < 64; i += 5) {
      const float x = float(plane.origin.x + plane.scale * i);
      const float y = float(plane.origin.y + plane.scale * j);
      const float z = float(plane.origin.z);
      float frequency = 1, amplitude = 1, sum = 0, absSum = 0, ridgeSum = 0, previous = 1;
      for (int octave = 0; octave < 4; ++octave) {
        const float n =
            stb_perlin_noise3_seed(x * frequency, y * frequency, z * frequency, 0, 0, 0, octave);
        sum += n * amplitude;
        absSum += std::fabs(n) * amplitude;
        float r = 1.0f - std::fabs(n);
        r = r * r;
        ridgeSum += r * (amplitude * 0.5f) * previous;  // stb starts ridge at 0.5
        previous = r;
        frequency *= 2;
        amplitude *= 0.5f;
      }
      const std::size_t at = std::size_t(j) * 64 + std::size_t(i);
      EXPECT_NEAR(fbmImage[at], sum, 1e-6) << i << "," << j;
      EXPECT_NEAR(turbulenceImage[at], absSum, 1e-6) << i << "," << j;
      EXPECT_NEAR(ridgeImage[at], ridgeSum, 1e-6) << i << "," << j;
    }
  }
}

}  // namespace
}  // namespace noisegen::bench
