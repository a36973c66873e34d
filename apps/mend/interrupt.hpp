#pragma once
// Ctrl-C (SIGINT) in every command. A command whose search can stop early (schedule, recover) holds a
// StopOnInterrupt for its whole run: the first Ctrl-C asks the planner to stop, and the best result found
// so far is reported, marked as interrupted; a second Ctrl-C ends the process. Every other command ends at
// once (the default action), except while output files are being written: io::write_outputs keeps Ctrl-C
// back until the files are whole, so no half-written file is left behind.
#include <atomic>
#include <filesystem>
#include <string_view>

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

// A folder of the command's own (mend eval's scratch repository) in $TMPDIR, else /tmp, removed with the
// files in it when the command ends: normally, or by a signal that ends it (SIGTERM, SIGHUP, SIGQUIT, a
// second Ctrl-C). Only kill -9 can leave it behind. One at a time.
class TemporaryFolder {
 public:
  explicit TemporaryFolder(std::string_view prefix);  // empty path() when it could not be made
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  struct sigaction previous_[3] {};  // of SIGTERM, SIGHUP, SIGQUIT
};

}  // namespace mend::cli
