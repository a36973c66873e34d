#pragma once
// Ctrl-C (SIGINT) in every command. A command whose search can stop early (schedule, recover) holds a
// StopOnInterrupt for its whole run: the first Ctrl-C asks the planner to stop, and the best result found
// so far is reported, marked as interrupted; a second Ctrl-C ends the process. Every other command ends at
// once (the default action), except while an output file is being written: a HoldInterrupt keeps Ctrl-C
// back until the file is whole, so no half-written file is left behind.
#include <atomic>

#include <signal.h>

namespace mend::cli {

class StopOnInterrupt {
 public:
  StopOnInterrupt();
  ~StopOnInterrupt();
  StopOnInterrupt(const StopOnInterrupt&) = delete;
  StopOnInterrupt& operator=(const StopOnInterrupt&) = delete;
  // For schedule::PlanOptions::cancel.
  [[nodiscard]] const std::atomic<bool>* flag() const;
  [[nodiscard]] bool interrupted() const;

 private:
  struct sigaction previous_ {};
};

class HoldInterrupt {
 public:
  HoldInterrupt();
  ~HoldInterrupt();  // a Ctrl-C that came meanwhile takes effect here
  HoldInterrupt(const HoldInterrupt&) = delete;
  HoldInterrupt& operator=(const HoldInterrupt&) = delete;

 private:
  sigset_t previous_{};
};

}  // namespace mend::cli
