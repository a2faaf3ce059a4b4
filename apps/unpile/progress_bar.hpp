#pragma once
// Progress of long runs on stderr (generate, oracle, agree, analyze).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace unpile::cli {

// A one-line progress bar on stderr, drawn only when stderr is a terminal or
// --progress asks for it; redrawn at most every 0.2 s.
class ProgressBar {
 public:
  ProgressBar(bool forced, std::string label) : enabled_(forced || ::isatty(2)), label_(std::move(label)) {}
  ~ProgressBar() { finish(); }
  void update(long done, long total, const std::string& note = "") {
    if (!enabled_ || total <= 0) return;
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && done == last_done_ && now - last_ < std::chrono::milliseconds(200)) return;
    if (drawn_ && done < total && now - last_ < std::chrono::milliseconds(50)) return;
    last_ = now;
    last_done_ = done;
    drawn_ = true;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * done / total);
    std::string bar(filled, '#');
    bar += std::string(kWidth - filled, '.');
    std::fprintf(stderr, "\r%s [%s] %ld/%ld %s\033[K", label_.c_str(), bar.c_str(), done, total, note.c_str());
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_ && drawn_) std::fputc('\n', stderr);
    drawn_ = false;
  }

 private:
  bool enabled_;
  std::string label_;
  bool drawn_ = false;
  long last_done_ = -1;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace unpile::cli
