// The progress line of a run (stderr, when it is a terminal): the fraction done, a bar sized to
// the terminal and the time left, estimated from the rate at which work units complete.
#pragma once

#include <cstdint>
#include <string>

namespace arcid::exp {

// Time left from the completion rate of work units, smoothed: each completion contributes the
// rate since the previous one, averaged exponentially with time constant `smoothing_seconds`,
// so the estimate follows the current cost of a unit (later scenarios may cost more) without
// jumping with every unit. Units resumed from an earlier run count as done but not towards the
// rate. Between completions the rate is capped by one unit over the time waited, so a stall
// shows as a growing estimate rather than a frozen one.
class EtaEstimator {
 public:
  EtaEstimator(std::int64_t total, std::int64_t resumed, double smoothing_seconds = 20.0);
  // `done` units (resumed ones included) are complete `elapsed` seconds after the start.
  void update(double elapsed, std::int64_t done);
  [[nodiscard]] double fraction() const;
  // NaN until a unit has completed in this run; 0 when all are done.
  [[nodiscard]] double seconds_left() const;

 private:
  std::int64_t total_;
  std::int64_t done_;
  double smoothing_;
  double rate_ = 0.0;  // units per second; 0: no completion yet
  double last_completion_ = 0.0;
  double now_ = 0.0;
};

// "label [####      ]  42%  ETA 1m05s": exactly `columns` − 1 characters or fewer (never
// wrapping, so a carriage return redraws it in place), the bar taking the room left.
// `seconds_left` NaN prints "ETA --".
std::string progress_line(const std::string& label, double fraction, double seconds_left,
                          int columns);

// Width of the terminal on stderr; 80 when it cannot be told.
int terminal_columns();

}  // namespace arcid::exp
