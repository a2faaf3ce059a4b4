// Stop requests by signal (stop_signals.hpp).
#include "stop_signals.hpp"

#include <atomic>
#include <csignal>

namespace unpile::cli {
namespace {

std::atomic<int> received{0};  // lock-free, so the handler may set it
static_assert(std::atomic<int>::is_always_lock_free);

struct sigaction previous_int, previous_term;

void onSignal(int signal) { received.store(signal); }

}  // namespace

StopOnSignals::StopOnSignals() {
  received.store(0);
  struct sigaction action = {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: the handler is used once, so the second signal ends the run;
  // SA_RESTART: a write in progress is not cut short by the first.
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
}

StopOnSignals::~StopOnSignals() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

bool StopOnSignals::requested() { return received.load() != 0; }

int StopOnSignals::exitStatus() { return 128 + received.load(); }

const char* StopOnSignals::signalName() { return received.load() == SIGTERM ? "SIGTERM" : "SIGINT"; }

}  // namespace unpile::cli
