#include "arcid/experiments/progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace arcid::exp {

EtaEstimator::EtaEstimator(std::int64_t total, std::int64_t resumed, double smoothing_seconds)
    : total_(total), done_(resumed), smoothing_(smoothing_seconds) {}

void EtaEstimator::update(double elapsed, std::int64_t done) {
  now_ = elapsed;
  if (done <= done_) return;
  const double dt = elapsed - last_completion_;
  const double rate =
      dt > 0.0 ? static_cast<double>(done - done_) / dt : std::numeric_limits<double>::infinity();
  if (rate_ == 0.0 || !std::isfinite(rate_)) {
    rate_ = rate;
  } else if (std::isfinite(rate)) {
    const double weight = 1.0 - std::exp(-dt / smoothing_);
    rate_ += weight * (rate - rate_);
  }
  done_ = done;
  last_completion_ = elapsed;
}

double EtaEstimator::fraction() const {
  return total_ > 0 ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
}

double EtaEstimator::seconds_left() const {
  if (done_ >= total_) return 0.0;
  if (rate_ == 0.0) return std::numeric_limits<double>::quiet_NaN();
  const double waited = now_ - last_completion_;
  const double rate = waited > 0.0 ? std::min(rate_, 1.0 / waited) : rate_;
  if (!std::isfinite(rate)) return 0.0;
  return static_cast<double>(total_ - done_) / rate;
}

std::string progress_line(const std::string& label, double fraction, double seconds_left,
                          int columns) {
  char tail[48];
  if (std::isnan(seconds_left)) {
    std::snprintf(tail, sizeof tail, "] %3d%%  ETA --", static_cast<int>(100 * fraction));
  } else {
    const long long s = std::llround(std::min(seconds_left, 359999.0));
    if (s >= 3600) {
      std::snprintf(tail, sizeof tail, "] %3d%%  ETA %lldh%02lldm",
                    static_cast<int>(100 * fraction), s / 3600, s % 3600 / 60);
    } else {
      std::snprintf(tail, sizeof tail, "] %3d%%  ETA %lldm%02llds",
                    static_cast<int>(100 * fraction), s / 60, s % 60);
    }
  }
  const std::string end(tail);
  const int room = std::max(columns - 1, 1);
  // The label gives way first (down to 8 characters), then the bar (down to nothing).
  const int fixed = static_cast<int>(end.size()) + 2;  // " [" and the tail
  std::string name = label;
  const int bar_wanted = 10;
  if (static_cast<int>(name.size()) + fixed + bar_wanted > room) {
    name.resize(static_cast<std::size_t>(std::clamp(room - fixed - bar_wanted,
                                                    std::min<int>(8, static_cast<int>(name.size())),
                                                    static_cast<int>(name.size()))));
  }
  const int bar = std::clamp(room - fixed - static_cast<int>(name.size()), 0, 50);
  const int filled = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * bar);
  std::string line = name + " [" + std::string(static_cast<std::size_t>(filled), '#') +
                     std::string(static_cast<std::size_t>(bar - filled), ' ') + end;
  if (static_cast<int>(line.size()) > room) line.resize(static_cast<std::size_t>(room));
  return line;
}

int terminal_columns() {
  winsize w{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  return 80;
}

}  // namespace arcid::exp
