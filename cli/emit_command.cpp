#include "cli/emit_command.h"

#include <cstdio>

#include "cli/progress.h"
#include "run/emit_job.h"

namespace noisegen::cli {
namespace {

int runEmit(const Fields& fields) {
  auto job = emitJobFromFields(fields);
  if (!job) return reportError(job.error());
  Progress progress("emit", "outputs", static_cast<std::int64_t>(job->entries.size()), 1.0);
  auto timings = runEmitJob(*job, stdout, [&](int done, int total) {
    if (total > 1) progress.update(done);
  });
  progress.clear();
  if (!timings) return reportError(timings.error());
  if (fields.given("timings")) {
    for (const EmitTiming& timing : *timings) {
      std::fprintf(stderr, "noisegen: emit %s: %.3f ms\n", timing.output.c_str(), timing.ms);
    }
  }
  return 0;
}

}  // namespace

void registerEmit(CLI::App& app, Action& action) {
  registerFieldCommand(app, action, Command::emit,
                       "Emit GLSL, SPIR-V or a C header for a variant (or a manifest of variants)",
                       runEmit);
}

}  // namespace noisegen::cli
