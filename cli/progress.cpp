#include "cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace noisegen::cli {

Progress::Progress(std::string what, std::string unit, std::int64_t total, double itemsPerUnit)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      total_(total),
      itemsPerUnit_(itemsPerUnit),
      visible_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { clear(); }

void Progress::clear() {
  if (!printed_) return;
  std::fprintf(stderr, "\r%*s\r", 100, "");
  std::fflush(stderr);
  printed_ = false;
}

void Progress::update(std::int64_t done, const std::string& note) {
  if (!visible_ || total_ <= 0) return;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = seconds > 0 ? double(done) / seconds : 0;
  const double left = rate > 0 ? double(total_ - done) / rate : 0;
  // Pixels are counted in millions per second; outputs one by one.
  const bool millions = itemsPerUnit_ > 1;
  std::fprintf(stderr, "\rnoisegen: %s %lld/%lld %s (%d%%), %.1f %s, %.1f s left %-40.40s",
               what_.c_str(), static_cast<long long>(done), static_cast<long long>(total_),
               unit_.c_str(), static_cast<int>(100 * done / total_),
               millions ? rate * itemsPerUnit_ * 1e-6 : rate, millions ? "M/s" : "/s", left,
               note.c_str());
  std::fflush(stderr);
  printed_ = true;
}

}  // namespace noisegen::cli
