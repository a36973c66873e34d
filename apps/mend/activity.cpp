#include "activity.hpp"

#include "command.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <string_view>

namespace mend::cli {
namespace {

const Activity* innermost = nullptr;
// The innermost step an exception left, copied while the stack unwinds (the Activity is gone by the time the
// exception is caught); cleared when the next step begins. A fixed buffer: reporting must not allocate.
char left_by_exception[1024];
// Given back when an allocation first fails, so that unwinding and the report find memory.
void* reserve = nullptr;
constexpr std::size_t reserve_bytes = 4u << 20;
std::terminate_handler default_terminate = nullptr;

void copy_step(const std::string& what) {
  const std::size_t n = std::min(what.size(), sizeof left_by_exception - 1);
  std::memcpy(left_by_exception, what.data(), n);
  left_by_exception[n] = '\0';
}

void write_stderr(std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(STDERR_FILENO, text.data(), text.size());
    if (n <= 0) return;
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

void print_report() {
  const char* step = left_by_exception[0] != '\0' ? left_by_exception
                     : innermost                  ? innermost->what()
                                                  : "running the command";
  write_stderr("mend: out of memory while ");
  write_stderr(step);
  write_stderr(
      ": give mend less input (a smaller cell, fewer products) or more memory (a higher `ulimit -v`, fewer other "
      "programs running); an output file is written whole or not at all (exit 2)\n");
}

void give_back_reserve() {
  std::free(reserve);
  reserve = nullptr;
  std::set_new_handler(nullptr);  // the next failure throws at once
  throw std::bad_alloc();
}

[[noreturn]] void on_terminate() {
  if (const std::exception_ptr e = std::current_exception()) {
    try {
      std::rethrow_exception(e);
    } catch (const std::bad_alloc&) {
      print_report();
      ::_exit(bad_input);  // no destructors or atexit handlers: they could allocate again
    } catch (...) {
    }
  }
  if (default_terminate) default_terminate();
  std::abort();
}

}  // namespace

Activity::Activity(std::string what)
    : what_(std::move(what)), outer_(innermost), unwinding_(std::uncaught_exceptions()) {
  left_by_exception[0] = '\0';  // a step begins: an exception before it was handled
  innermost = this;
}

Activity::~Activity() {
  if (std::uncaught_exceptions() > unwinding_ && left_by_exception[0] == '\0') copy_step(what_);
  innermost = outer_;
}

void handle_out_of_memory() {
  reserve = std::malloc(reserve_bytes);
  std::set_new_handler(give_back_reserve);
  default_terminate = std::set_terminate(on_terminate);
}

int report_out_of_memory() {
  print_report();
  return bad_input;
}

}  // namespace mend::cli
