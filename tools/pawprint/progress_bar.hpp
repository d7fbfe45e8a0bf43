// SPDX-License-Identifier: Apache-2.0
// A one-line progress bar on stderr for long commands:
//   [#########...........] 1234/2080  412.3/s  elapsed 3.0 s  left 2.1 s
// Redrawn at most every 0.1 s (and at the end); silent when stderr is not a terminal, except for
// the final line.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace pawprint::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, long total)
      : label_(std::move(label)), total_(total), tty_(isatty(STDERR_FILENO) != 0) {}
  ~ProgressBar() { finish(); }

  void tick(long done) {
    done_ = done;
    const double now = elapsed_s();
    if (tty_ && (now - last_draw_s_ >= 0.1 || done_ >= total_)) {
      last_draw_s_ = now;
      draw('\r');
    }
  }
  /// Prints the final line (once).
  void finish() {
    if (finished_) return;
    finished_ = true;
    draw(tty_ ? '\r' : '\0');
    std::fputc('\n', stderr);
  }
  double elapsed_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  void draw(char prefix) {
    constexpr int kWidth = 28;
    const double t = elapsed_s();
    const double fraction = total_ > 0 ? static_cast<double>(done_) / total_ : 1.0;
    const double rate = t > 0 ? done_ / t : 0.0;
    const double left = rate > 0 ? (total_ - done_) / rate : 0.0;
    std::string bar(kWidth, '.');
    for (int i = 0; i < static_cast<int>(fraction * kWidth + 1e-9) && i < kWidth; ++i) bar[i] = '#';
    if (prefix != '\0') std::fputc(prefix, stderr);
    std::fprintf(stderr, "%s [%s] %ld/%ld  %.1f/s  elapsed %.1f s  left %.1f s ", label_.c_str(),
                 bar.c_str(), done_, total_, rate, t, left);
    std::fflush(stderr);
  }

  std::string label_;
  long total_ = 0;
  long done_ = 0;
  bool tty_ = false;
  bool finished_ = false;
  double last_draw_s_ = -1.0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace pawprint::cli
