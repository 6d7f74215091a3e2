#pragma once
// Progress of a long run on stderr: what was reached, steps per second and
// the time left. On a terminal one line is rewritten in place; otherwise
// (a log file, a batch job) one line is printed every few seconds.
#include <chrono>
#include <cstdint>
#include <string>

namespace triax::stage {

class ProgressLine {
 public:
  // enabled = false prints nothing at all (--quiet).
  explicit ProgressLine(std::string program, double log_interval_seconds = 5.0, bool enabled = true);
  // fraction: share of the work done (0..1; NaN: unknown, no time left is
  // shown); steps: steps taken so far.
  void update(double fraction, std::uint64_t steps, std::uint64_t particles, const std::string& reached);
  // A last line with the totals.
  void finish(std::uint64_t steps, std::uint64_t particles, const std::string& reached);

 private:
  void print(double fraction, std::uint64_t steps, std::uint64_t particles, const std::string& reached, bool last);

  std::string program_;
  double interval_;
  bool terminal_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_print_;
  std::uint64_t first_steps_ = 0;
  double first_fraction_ = 0.0;
  bool started_ = false;
};

// Seconds left to reach fraction 1, at the pace from first_fraction (where
// this process started: a resumed run starts part-way) to fraction in
// `elapsed` seconds. NaN while nothing has been done yet or the fraction is
// unknown; 0 when done.
double time_left_seconds(double elapsed, double first_fraction, double fraction);

// "1 h 02 min", "3 min 12 s", "45 s".
std::string format_duration(double seconds);

}  // namespace triax::stage
