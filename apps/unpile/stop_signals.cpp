// Stop requests by signal (stop_signals.hpp).
#include "stop_signals.hpp"

#include <atomic>
#include <csignal>

namespace unpile::cli {
namespace {

std::atomic<int> received{0};  // lock-free, so the handler may set it
static_assert(std::atomic<int>::is_always_lock_free);

struct sigaction previous_int, previous_term;

void onSignal(int signal) {
  int none = 0;
  received.compare_exchange_strong(none, signal);  // the first signal names the stop and the exit status
  std::signal(SIGINT, SIG_DFL);  // a second signal of either kind ends the run at once
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace

StopOnSignals::StopOnSignals() {
  received.store(0);
  struct sigaction action = {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write in progress is not cut short by the first signal
  // A signal the caller ignores (nohup, a background job) stays ignored.
  sigaction(SIGINT, nullptr, &previous_int);
  sigaction(SIGTERM, nullptr, &previous_term);
  if (previous_int.sa_handler != SIG_IGN) sigaction(SIGINT, &action, nullptr);
  if (previous_term.sa_handler != SIG_IGN) sigaction(SIGTERM, &action, nullptr);
}

StopOnSignals::~StopOnSignals() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

bool StopOnSignals::requested() { return received.load() != 0; }

int StopOnSignals::exitStatus() { return 128 + received.load(); }

const char* StopOnSignals::signalName() { return received.load() == SIGTERM ? "SIGTERM" : "SIGINT"; }

}  // namespace unpile::cli
