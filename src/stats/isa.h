// What the disassembly of an AMD shader says that the driver's statistics do
// not: how many vector memory reads it issues (RADV 22.3 counts VMEM clauses,
// not instructions), which of them are filtered texture samples, and which
// instructions sit inside loops (so that a loop's body can be counted as
// often as it runs, stats/collect.h).
#pragma once

#include <array>
#include <string_view>

namespace noisegen::stats {

struct IsaTally {
  double instructions = 0;  // lines that carry an instruction
  double vmemLoads = 0;     // vector memory reads: image_*, buffer_load*, global_load*, ...
  double imageSamples = 0;  // of those, filtered texture reads (image_sample*, image_gather4*)
  double bufferLoads = 0;   // of those, buffer reads (buffer_load*, tbuffer_load*, global_load*)
  double scratchLoads = 0;  // scratch_load* (spill reloads on GFX9 and later)
  double vmemStores = 0;    // buffer_store*, global_store*, image_store*, ...
  double scalarLoads = 0;   // s_load*, s_buffer_load*: uniform data (push constants, tables)
  // Vector ALU instructions that issue at a quarter of the full rate or
  // slower on GCN and RDNA: 32-bit integer multiplies (v_mul_lo/hi_u32/i32,
  // v_mad_u64_u32), transcendentals (v_rcp, v_rsq, v_sqrt, v_exp, v_log,
  // v_sin, v_cos) and double precision (*_f64). Each costs the issue cycles
  // of four or more full-rate instructions.
  double slowAlu = 0;

  IsaTally& operator+=(const IsaTally& other);
  IsaTally operator*(double passes) const;
};

struct IsaCounts {
  // [0] outside every loop, [1] inside one loop, [2] inside two or more. A
  // loop is the code from a label to a branch back to it.
  std::array<IsaTally, 3> byLoopDepth{};

  // Every instruction once.
  IsaTally total() const;
  // Depth 1 counted passes[0] times, depth 2 passes[1] times.
  IsaTally executed(const std::array<double, 2>& passes) const;
};

// Counts over RADV's "Assembly" representation: one instruction per line,
// "  mnemonic operands ; encoding", labels "BB3:" on lines of their own.
// Labels and comments are not instructions.
IsaCounts countIsa(std::string_view disassembly);

}  // namespace noisegen::stats
