#include "stage/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace triax::stage {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  char buffer[64];
  const auto s = static_cast<long long>(seconds + 0.5);
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%lld h %02lld min", s / 3600, (s % 3600) / 60);
  else if (s >= 60)
    std::snprintf(buffer, sizeof buffer, "%lld min %02lld s", s / 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%lld s", s);
  return buffer;
}

double time_left_seconds(double elapsed, double first_fraction, double fraction) {
  if (std::isnan(fraction)) return NAN;
  if (fraction >= 1) return 0.0;
  const double done = fraction - first_fraction;
  if (!(done > 0) || !(elapsed > 0)) return NAN;
  return elapsed / done * (1 - fraction);
}

ProgressLine::ProgressLine(std::string program, double log_interval_seconds, bool enabled)
    : program_(std::move(program)),
      interval_(log_interval_seconds),
      terminal_(isatty(STDERR_FILENO) == 1),
      enabled_(enabled) {
  start_ = last_print_ = std::chrono::steady_clock::now();
}

void ProgressLine::update(double fraction, std::uint64_t steps, std::uint64_t particles, const std::string& reached) {
  const auto now = std::chrono::steady_clock::now();
  if (!started_) {
    // Rates and the time left count from the first update, so a resumed
    // run's are honest: its fraction starts part-way.
    started_ = true;
    first_steps_ = steps;
    first_fraction_ = std::isnan(fraction) ? 0.0 : fraction;
    start_ = now;
  }
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since < (terminal_ ? 0.25 : interval_)) return;
  last_print_ = now;
  print(fraction, steps, particles, reached, false);
}

void ProgressLine::finish(std::uint64_t steps, std::uint64_t particles, const std::string& reached) {
  print(1.0, steps, particles, reached, true);
}

void ProgressLine::print(double fraction, std::uint64_t steps, std::uint64_t particles, const std::string& reached,
                         bool last) {
  if (!enabled_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(steps - first_steps_) / elapsed : 0.0;
  const double left = time_left_seconds(elapsed, first_fraction_, fraction);
  char line[512];
  if (last)
    std::snprintf(line, sizeof line, "%s: %s | %llu steps | %.3g steps/s | %.3g particle-steps/s | %s", program_.c_str(),
                  reached.c_str(), static_cast<unsigned long long>(steps), rate, rate * static_cast<double>(particles),
                  format_duration(elapsed).c_str());
  else if (std::isnan(fraction))  // no honest estimate of the time left: show the work done
    std::snprintf(line, sizeof line, "%s: %s | %.3g steps/s | %s so far", program_.c_str(), reached.c_str(), rate,
                  format_duration(elapsed).c_str());
  else
    std::snprintf(line, sizeof line, "%s: %s | %.1f %% | %.3g steps/s | %s left", program_.c_str(), reached.c_str(),
                  100.0 * fraction, rate, format_duration(left).c_str());
  if (terminal_)
    std::fprintf(stderr, "\r\033[K%s%s", line, last ? "\n" : "");
  else
    std::fprintf(stderr, "%s\n", line);
  std::fflush(stderr);
}

}  // namespace triax::stage
