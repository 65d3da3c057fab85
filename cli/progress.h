// Progress of long work on stderr, only when stderr is a terminal, so logs
// and build output stay clean: "noisegen: render 1024/4096 rows (25%),
// 150.2 M/s, 3.1 s left". The line is erased when the work ends.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace noisegen::cli {

class Progress {
 public:
  // `unit` names what is counted ("rows"); `itemsPerUnit` > 1 converts units
  // into items for a rate in millions per second (pixels per row); 1 shows
  // units per second.
  Progress(std::string what, std::string unit, std::int64_t total, double itemsPerUnit);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `note` names the item in hand (a variant, say).
  void update(std::int64_t done, const std::string& note = {});

  // Erases the line (before a table or an error message); also on destruction.
  void clear();

  // Whether anything is shown (stderr is a terminal).
  bool visible() const { return visible_; }

 private:
  std::string what_;
  std::string unit_;
  std::int64_t total_;
  double itemsPerUnit_;
  bool visible_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace noisegen::cli
