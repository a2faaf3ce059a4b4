#pragma once
// SIGINT and SIGTERM during a long run (generate --count, oracle, agree): the
// first asks the run to stop at its next safe point (whole files written, the
// item in progress dropped); a second one ends the process at once, as by default.
namespace unpile::cli {

class StopOnSignals {
 public:
  StopOnSignals();   // installs the handlers
  ~StopOnSignals();  // puts the previous ones back
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

  static bool requested();  // a signal came; safe from any thread
  // The exit status of a run stopped by the signal: 128 + its number (130 for SIGINT).
  static int exitStatus();
  static const char* signalName();  // "SIGINT" or "SIGTERM"
};

}  // namespace unpile::cli
