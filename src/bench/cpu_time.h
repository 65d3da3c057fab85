// CPU time of this process: user plus system, summed over every thread
// (lavapipe's worker threads included, since they run inside the process).
#pragma once

namespace noisegen::bench {

// Milliseconds of CPU time used so far; differences time a piece of work.
// Unlike wall time this barely changes when other processes share the CPUs,
// which is what makes side-by-side figures on a busy machine comparable.
double processCpuMilliseconds();

}  // namespace noisegen::bench
