// `noisegen emit` as a library call: a batch of outputs (one from flags, or a
// manifest's entries) generated in full before anything is written, so a
// failing entry leaves every file as it was; then each output, its metadata
// and its depfile written, only where the bytes change.
#pragma once

#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "request/fields.h"
#include "run/emit.h"
#include "util/result.h"

namespace noisegen {

struct EmitJob {
  std::vector<ManifestEntry> entries;
  std::string manifest;           // the manifest file (a dependency of every output), or ""
  bool depfilePerOutput = false;  // -MD: OUT.d next to each output
  std::string depfile;            // -MF: one depfile for every output, or ""
  std::optional<std::filesystem::path> templateDir;  // read templates here, else embedded
};

// The job described by emit's fields: the one output of the flags, or the
// entries of --manifest (whose per-output fields may then not be flags).
Result<EmitJob> emitJobFromFields(const Fields& fields);

struct EmitTiming {
  std::string output;
  double ms = 0;
};

// Called after each output is generated with the count so far and the total.
using EmitProgress = std::function<void(int done, int total)>;

// Runs the job; "-" outputs go to `standardOutput`, whose error flag tells
// whether they got there (the caller flushes and checks it).
Result<std::vector<EmitTiming>> runEmitJob(const EmitJob& job, std::FILE* standardOutput,
                                           const EmitProgress& progress = {});

}  // namespace noisegen
