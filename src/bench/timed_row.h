// A bench row ready to be timed a run at a time: a GPU variant or custom
// function (gpu_bench.h) or a CPU peer (cpu_peers.h). timeAlone gives one row
// its warm-up and repeats back to back; timeInterleaved (bench --interleave)
// gives every row its warm-up and then times rounds of one run of each row in
// turn, so that a slow stretch of a shared machine falls on all of them alike
// and the rows' runs of one round are neighbours in time.
#pragma once

#include <functional>
#include <vector>

#include "bench/report.h"
#include "util/result.h"

namespace noisegen::bench {

struct BenchOptions;  // bench/gpu_bench.h

struct TimedRow {
  Row row;  // named and described; each timed run appends to runMs and cpuRunMs
  // One run: its time in milliseconds (GPU timestamps, or wall time); with
  // `last` it also sets row.checksum.
  std::function<Result<double>(Row& row, bool last)> run;
  // After the last run, if set (a GPU row reads its pipeline time).
  std::function<void(Row& row)> finish;
};

// The row's warm-up, then its repeats back to back.
Result<Row> timeAlone(TimedRow timed, const BenchOptions& options);

// Every row's warm-up, then `repeat` rounds of one timed run of each row, in
// the order given; the rows come back in that order.
Result<std::vector<Row>> timeInterleaved(std::vector<TimedRow> rows, const BenchOptions& options);

}  // namespace noisegen::bench
