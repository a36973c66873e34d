#pragma once
// What a command is doing, and on which file, for the one message a failure with no place of its own gets:
// running out of memory. A command holds an Activity for each step ("reading 'cell.yaml'", "writing
// 'out.yaml'"); when memory runs out, main() reports the innermost step that was under way, the fix (less input
// or more memory) and exits 2, whether the std::bad_alloc reaches it or ends the process from a place that
// cannot throw (std::terminate). Everything the report needs is set aside beforehand, so it allocates nothing.
#include <string>

namespace mend::cli {

class Activity {
 public:
  // `what` is a phrase such as "reading 'cell.yaml'".
  explicit Activity(std::string what);
  ~Activity();
  Activity(const Activity&) = delete;
  [[nodiscard]] const char* what() const { return what_.c_str(); }
  Activity& operator=(const Activity&) = delete;

 private:
  std::string what_;
  const Activity* outer_;
  int unwinding_;  // exceptions in flight when the step began
};

// Installs the out-of-memory handling for the whole process: a reserve of memory given back when an
// allocation first fails (so unwinding and the report have room), and a terminate handler that reports a
// std::bad_alloc instead of aborting. Called once, first thing in main().
void handle_out_of_memory();

// Prints the report for a std::bad_alloc caught in main() and returns the exit code (2).
int report_out_of_memory();

}  // namespace mend::cli
