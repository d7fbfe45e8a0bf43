// SPDX-License-Identifier: Apache-2.0
// The scheduler's clock is injected so that simulated runs are deterministic and fast.
#pragma once

#include <chrono>

namespace pawprint {

class Clock {
 public:
  virtual ~Clock() = default;
  /// Seconds since the clock's start.
  virtual double now_s() const = 0;
  /// Blocks (real time) or jumps (simulated time) until now_s() >= t_s.
  virtual void sleep_until(double t_s) = 0;
};

/// Simulated time: sleep_until jumps; nothing ever waits.
class SimClock final : public Clock {
 public:
  double now_s() const override { return now_s_; }
  void sleep_until(double t_s) override {
    if (t_s > now_s_) now_s_ = t_s;
  }

 private:
  double now_s_ = 0.0;
};

/// Wall-clock time from std::chrono::steady_clock, starting at construction.
class RealTimeClock final : public Clock {
 public:
  RealTimeClock() : start_(std::chrono::steady_clock::now()) {}
  double now_s() const override;
  void sleep_until(double t_s) override;

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace pawprint
