#include "bench/cpu_peers.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <glm/gtc/noise.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <thread>
#include <vector>

#include "bench/cpu_time.h"
#include "ref/reference.h"

#if NOISEGEN_HAVE_STB_PERLIN
#define STB_PERLIN_IMPLEMENTATION  // the one translation unit that holds stb_perlin's code
#include <stb/stb_perlin.h>
#endif
#if NOISEGEN_HAVE_LIBNOISE
#include <libnoise/noise.h>
#endif

namespace noisegen::bench {
namespace {

using Clock = std::chrono::steady_clock;

// Calls noise(x, y, z) at every pixel of rows [firstRow, lastRow), with the
// pixel position in double as Plane defines it (3D: z from the origin).
template <typename Noise>
void fillGrid(const Plane& plane, int firstRow, int lastRow, float* out, Noise noise) {
  const double z = plane.origin.z;
  for (int j = firstRow; j < lastRow; ++j) {
    const double y = plane.origin.y + plane.scale * j;
    float* row = out + std::size_t(j) * std::size_t(plane.width);
    for (int i = 0; i < plane.width; ++i) {
      row[i] = static_cast<float>(noise(plane.origin.x + plane.scale * i, y, z));
    }
  }
}

// noisegen's own reference at exactly the points the GPU evaluates (samplePoint()).
void fillReference(const Variant& variant, const Plane& plane, int firstRow, int lastRow,
                   float* out) {
  const PlaneParams params = planeParams(plane, variant.dim);
  for (int j = firstRow; j < lastRow; ++j) {
    float* row = out + std::size_t(j) * std::size_t(plane.width);
    for (int i = 0; i < plane.width; ++i) {
      row[i] = static_cast<float>(ref::noise(variant, samplePoint(params, i, j)));
    }
  }
}

void fillReferenceModified(const Plane& plane, int firstRow, int lastRow, float* out) {
  fillReference(Variant{3, Gradient::corner, Hash::mod61, Fade::quintic, Split::compute, 0}, plane,
                firstRow, lastRow, out);
}

void fillReferenceImproved(const Plane& plane, int firstRow, int lastRow, float* out) {
  fillReference(Variant{3, Gradient::edge, Hash::perm, Fade::quintic, Split::compute, 0}, plane,
                firstRow, lastRow, out);
}

void fillGlmPerlin(const Plane& plane, int firstRow, int lastRow, float* out) {
  fillGrid(plane, firstRow, lastRow, out, [](double x, double y, double z) {
    return glm::perlin(glm::vec3(float(x), float(y), float(z)));
  });
}

void fillGlmSimplex(const Plane& plane, int firstRow, int lastRow, float* out) {
  fillGrid(plane, firstRow, lastRow, out, [](double x, double y, double z) {
    return glm::simplex(glm::vec3(float(x), float(y), float(z)));
  });
}

#if NOISEGEN_HAVE_STB_PERLIN
void fillStbPerlin(const Plane& plane, int firstRow, int lastRow, float* out) {
  fillGrid(plane, firstRow, lastRow, out, [](double x, double y, double z) {
    return stb_perlin_noise3(float(x), float(y), float(z), 0, 0, 0);
  });
}

// The fractal rows' peers, with the bench's fractal parameters: 4 octaves,
// lacunarity 2, gain 0.5 (d3-...-fbm-o4-l2-g0.5 and its kin).
constexpr float kLacunarity = 2.0f;
constexpr float kGain = 0.5f;
constexpr int kOctaves = 4;

void fillStbFbm(const Plane& plane, int firstRow, int lastRow, float* out) {
  fillGrid(plane, firstRow, lastRow, out, [](double x, double y, double z) {
    return stb_perlin_fbm_noise3(float(x), float(y), float(z), kLacunarity, kGain, kOctaves);
  });
}

void fillStbTurbulence(const Plane& plane, int firstRow, int lastRow, float* out) {
  fillGrid(plane, firstRow, lastRow, out, [](double x, double y, double z) {
    return stb_perlin_turbulence_noise3(float(x), float(y), float(z), kLacunarity, kGain, kOctaves);
  });
}

void fillStbRidge(const Plane& plane, int firstRow, int lastRow, float* out) {
  fillGrid(plane, firstRow, lastRow, out, [](double x, double y, double z) {
    return stb_perlin_ridge_noise3(float(x), float(y), float(z), kLacunarity, kGain, 1.0f,
                                   kOctaves);
  });
}
#endif

#if NOISEGEN_HAVE_LIBNOISE
void fillLibnoisePerlin(const Plane& plane, int firstRow, int lastRow, float* out) {
  noise::module::Perlin perlin;  // frequency 1, standard quality, seed 0
  perlin.SetOctaveCount(1);
  fillGrid(plane, firstRow, lastRow, out,
           [&perlin](double x, double y, double z) { return perlin.GetValue(x, y, z); });
}
#endif

constexpr CpuPeer kPeers[] = {
    {"noisegen-ref modified", "ref::noise, d3-corner-mod61-quintic-compute (double, GLM)",
     fillReferenceModified},
    {"noisegen-ref improved", "ref::noise, d3-edge-perm-quintic-compute (double, GLM)",
     fillReferenceImproved},
    {"glm::perlin", "glm::perlin(glm::vec3), <glm/gtc/noise.hpp>", fillGlmPerlin},
    {"glm::simplex", "glm::simplex(glm::vec3), <glm/gtc/noise.hpp>", fillGlmSimplex},
#if NOISEGEN_HAVE_STB_PERLIN
    {"stb_perlin_noise3", "stb_perlin_noise3(x, y, z, 0, 0, 0), libstb-dev", fillStbPerlin},
    {"stb_perlin_fbm_noise3", "stb_perlin_fbm_noise3(x, y, z, 2, 0.5, 4), libstb-dev", fillStbFbm},
    {"stb_perlin_turbulence_noise3", "stb_perlin_turbulence_noise3(x, y, z, 2, 0.5, 4), libstb-dev",
     fillStbTurbulence},
    {"stb_perlin_ridge_noise3", "stb_perlin_ridge_noise3(x, y, z, 2, 0.5, 1, 4), libstb-dev",
     fillStbRidge},
#endif
#if NOISEGEN_HAVE_LIBNOISE
    {"libnoise Perlin", "noise::module::Perlin, SetOctaveCount(1), libnoise-dev",
     fillLibnoisePerlin},
#endif
};

}  // namespace

std::span<const CpuPeer> cpuPeers() { return kPeers; }

int hardwareThreads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

Result<TimedRow> prepareCpuPeer(const CpuPeer& peer, int threads, const BenchOptions& options) {
  if (threads < 1) return usageError(field("cpu-peers") + ": thread count must be at least 1");
  const Plane plane = benchPlane(options);
  threads = std::min(threads, plane.height);
  auto image =
      std::make_shared<std::vector<float>>(std::size_t(plane.width) * std::size_t(plane.height));
  TimedRow timed;
  timed.row.name = "cpu:" + std::string(peer.name) + " (" + std::to_string(threads) +
                   (threads == 1 ? " thread)" : " threads)");
  timed.row.backend = Backend::cpu;
  timed.row.dim = 3;
  timed.row.threads = threads;
  timed.row.timer = "wall";
  const auto fillRows = peer.fillRows;
  timed.run = [fillRows, plane, threads, image](Row& row, bool last) -> Result<double> {
    const auto start = Clock::now();
    std::vector<std::thread> workers;
    const auto rowOf = [&](int part) { return int(std::int64_t(plane.height) * part / threads); };
    for (int part = 1; part < threads; ++part) {
      workers.emplace_back(fillRows, std::cref(plane), rowOf(part), rowOf(part + 1), image->data());
    }
    fillRows(plane, 0, rowOf(1), image->data());
    for (std::thread& worker : workers) worker.join();
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    if (last) {
      double checksum = 0;
      for (float value : *image) checksum += value;
      row.checksum = checksum;
    }
    return ms;
  };
  return timed;
}

Result<Row> benchCpuPeer(const CpuPeer& peer, int threads, const BenchOptions& options) {
  auto timed = prepareCpuPeer(peer, threads, options);
  if (!timed) return timed.error();
  return timeAlone(std::move(*timed), options);
}

}  // namespace noisegen::bench
