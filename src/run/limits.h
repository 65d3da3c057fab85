// The numeric limits of every request, in one place: the library checks
// them, and the command line's help and errors quote them.
#pragma once

#include <cstdint>

namespace noisegen {

// A render's image: each side, and the default --max-pixels.
inline constexpr int kMaxRenderSide = 65536;
inline constexpr std::int64_t kDefaultMaxPixels = std::int64_t{1} << 30;
// Every lattice coordinate a plane reaches stays within +-1e9, inside int32.
inline constexpr double kMaxCoordinate = 1e9;

// Lookup textures of the texture-based splits.
inline constexpr int kDefaultTexelsPerUnit = 4;
inline constexpr int kMinTexelsPerUnit = 1;
inline constexpr int kMaxTexelsPerUnit = 32;
// Refused above this, before anything is allocated.
inline constexpr std::uint64_t kMaxLookupBytes = std::uint64_t{1} << 30;

// bench: each side of its grid (the CPU peers hold the whole image).
inline constexpr int kMaxBenchSide = 16384;
inline constexpr int kMaxBenchRepeat = 1000;

// compare: each panel's side.
inline constexpr int kMinPanel = 16;
inline constexpr int kMaxPanel = 4096;

// analyze: each slice's side, slices, samples in all, the period search, the
// histogram, and the words of a hash stream written to a file (1 GiB).
inline constexpr int kMinAnalyzeSide = 16;
inline constexpr int kMaxAnalyzeSide = 4096;
inline constexpr int kMaxAnalyzeSlices = 64;
inline constexpr std::int64_t kMaxAnalyzeSamples = std::int64_t{1} << 26;
inline constexpr int kMinAnalyzePeriod = 16;
inline constexpr int kMaxAnalyzePeriod = 4096;
inline constexpr int kMinHistogramBins = 4;
inline constexpr int kMaxHistogramBins = 1000;
inline constexpr std::int64_t kMaxHashStreamWords = std::int64_t{1} << 28;

// Inputs read whole: a manifest, a --custom GLSL file, a --matrix file, a
// template, a --lookup EXR.
inline constexpr std::uint64_t kMaxManifestBytes = std::uint64_t{16} << 20;
inline constexpr std::uint64_t kMaxCustomBytes = std::uint64_t{1} << 20;
inline constexpr std::uint64_t kMaxMatrixBytes = std::uint64_t{1} << 20;
inline constexpr std::uint64_t kMaxTemplateBytes = std::uint64_t{1} << 20;
inline constexpr std::uint64_t kMaxLookupFileBytes = std::uint64_t{4} << 30;

}  // namespace noisegen
