#pragma once
// Progress of long runs on stderr (generate, oracle, agree, analyze).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

namespace unpile::cli {

// "1m20s", "45s", "2h05m": the time left, as a person reads it.
inline std::string showDuration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, s / 60 % 60);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

// A progress line on stderr, drawn when stderr is a terminal or --progress asks
// for it: "oracle [####......] 12/40 piles, 310 removals, 1m20s left". On a
// terminal it is one line redrawn in place at most every 0.2 s; into a file or
// a pipe it is plain lines, at most one a second (and the last state), so that
// logs hold no carriage returns or escape sequences.
class ProgressBar {
 public:
  // `label` names the run, `unit` what `done` and `total` count.
  ProgressBar(bool forced, std::string label, std::string unit)
      : terminal_(::isatty(2)), enabled_(forced || terminal_), label_(std::move(label)), unit_(std::move(unit)),
        start_(std::chrono::steady_clock::now()) {}
  ~ProgressBar() { finish(); }

  // `note` follows the count ("310 removals"); `fraction` (0 to 1), when given,
  // is the share of the whole work done, for the time left, when `done` alone
  // is too coarse (one pile of many half simulated).
  void update(long done, long total, const std::string& note = "", double fraction = -1.0) {
    if (!enabled_ || total <= 0) return;
    const auto now = std::chrono::steady_clock::now();
    line_ = compose(done, total, note, fraction < 0.0 ? static_cast<double>(done) / total : fraction, now);
    shown_ = false;
    const auto since = now - last_;
    if (terminal_) {
      if (drawn_ && done == last_done_ && since < std::chrono::milliseconds(200)) return;
      if (drawn_ && done < total && since < std::chrono::milliseconds(50)) return;
    } else if (drawn_ && since < std::chrono::seconds(1)) {
      return;
    }
    last_ = now;
    last_done_ = done;
    show();
  }

  // Ends the line on a terminal; in a file, writes the last state if it was not.
  void finish() {
    if (!shown_ && !line_.empty()) show();
    if (terminal_ && drawn_) std::fputc('\n', stderr);
    drawn_ = false;
    line_.clear();
  }

 private:
  std::string compose(long done, long total, const std::string& note, double fraction,
                      std::chrono::steady_clock::time_point now) const {
    constexpr int kWidth = 30;
    const int filled = std::clamp(static_cast<int>(kWidth * done / total), 0, kWidth);
    std::string s = label_ + " [" + std::string(filled, '#') + std::string(kWidth - filled, '.') + "] " +
                    std::to_string(done) + "/" + std::to_string(total) + " " + unit_;
    if (!note.empty()) s += ", " + note;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (fraction > 0.0 && fraction < 1.0 && done < total)
      s += ", " + showDuration(elapsed * (1.0 - fraction) / fraction) + " left";
    return s;
  }

  void show() {
    if (terminal_) std::fprintf(stderr, "\r%s\033[K", line_.c_str());
    else std::fprintf(stderr, "%s\n", line_.c_str());
    std::fflush(stderr);
    drawn_ = true;
    shown_ = true;
  }

  bool terminal_;
  bool enabled_;
  std::string label_, unit_;
  std::chrono::steady_clock::time_point start_, last_;
  std::string line_;    // the latest state
  bool shown_ = true;   // ... is on screen
  bool drawn_ = false;  // something was written since the last finish()
  long last_done_ = -1;
};

}  // namespace unpile::cli
