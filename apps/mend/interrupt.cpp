#include "interrupt.hpp"

namespace mend::cli {
namespace {

std::atomic<bool> stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void on_interrupt(int) { stop_requested.store(true); }

}  // namespace

StopOnInterrupt::StopOnInterrupt() {
  stop_requested.store(false);
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // the handler runs once: a second Ctrl-C ends the process
  sigaction(SIGINT, &action, &previous_);
}

StopOnInterrupt::~StopOnInterrupt() { sigaction(SIGINT, &previous_, nullptr); }

const std::atomic<bool>* StopOnInterrupt::flag() const { return &stop_requested; }

bool StopOnInterrupt::interrupted() const { return stop_requested.load(); }

HoldInterrupt::HoldInterrupt() {
  sigset_t block;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigprocmask(SIG_BLOCK, &block, &previous_);
}

HoldInterrupt::~HoldInterrupt() { sigprocmask(SIG_SETMASK, &previous_, nullptr); }

}  // namespace mend::cli
