// What `noisegen stats` collected, written three ways as bench's results are
// (bench/report.h): an aligned table for people, JSON for scripts, CSV for
// spreadsheets; and the disassembly of each pipeline as files for --disasm.
#pragma once

#include <filesystem>
#include <string>

#include "stats/collect.h"
#include "util/result.h"

namespace noisegen::stats {

// A few header lines (driver, "compiler statistics, not timings"), one
// aligned line per row with the per-sample figures, and a legend.
std::string formatTable(const StatsReport& report);

// JSON: noisegen_version, driver{name, info}, optimize, note, rows[{name,
// family, architecture, form, main, samples_per_invocation, subgroup_size,
// statistics{<driver's name>: value}, isa{vmem_loads, image_samples,
// buffer_loads, scratch_loads, vmem_stores, scalar_loads, instructions},
// per_sample{instructions, vmem_loads, latency, inverse_throughput}}].
std::string toJson(const StatsReport& report);

// One header line, then one line per row with fixed columns (the driver's
// statistics RADV 22.3 reports, empty where a driver reports fewer).
std::string toCsv(const StatsReport& report);

// The file name of a row's disassembly: <name>.<form>.<family>.s, with a
// custom row's "custom:" written "custom-".
std::string disassemblyFileName(const StatsRow& row);

// Writes every row's disassembly into `folder` (which must exist), each file
// atomically. Rows need StatsRequest::keepDisassembly.
Status writeDisassembly(const StatsReport& report, const std::filesystem::path& folder);

}  // namespace noisegen::stats
