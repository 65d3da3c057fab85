// CPU noise libraries timed on the same grid as the GPU rows (benchPlane():
// 3D at z = 0.5, 1/64 lattice unit per pixel), each filling a W x H float
// image, on one thread or on several (rows split evenly, one std::thread per
// part). A checksum of the image after the last run keeps the compiler from
// dropping the work and lets a test see that values were computed.
#pragma once

#include <span>
#include <string_view>

#include "bench/gpu_bench.h"
#include "bench/report.h"
#include "bench/timed_row.h"
#include "util/result.h"

namespace noisegen::bench {

struct CpuPeer {
  std::string_view name;         // e.g. "stb_perlin_noise3"
  std::string_view description;  // what exactly is called
  // Fills rows [firstRow, lastRow) of the W x H image at `out` (row-major).
  void (*fillRows)(const Plane& plane, int firstRow, int lastRow, float* out);
};

// The peers this build links (stb_perlin and libnoise only when CMake found them).
std::span<const CpuPeer> cpuPeers();

// std::thread::hardware_concurrency(), at least 1.
int hardwareThreads();

// One peer ready to time (timed_row.h); the row is named
// "cpu:<name> (N thread[s])".
Result<TimedRow> prepareCpuPeer(const CpuPeer& peer, int threads, const BenchOptions& options);

// Times one peer, its repeats back to back.
Result<Row> benchCpuPeer(const CpuPeer& peer, int threads, const BenchOptions& options);

}  // namespace noisegen::bench
