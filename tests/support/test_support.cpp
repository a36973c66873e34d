#include "test_support.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <csignal>
#include <thread>
#include <chrono>
#include <random>
#include <stdexcept>

namespace mend::test {

std::filesystem::path lockheed_dir() {
  std::filesystem::path dir = std::filesystem::path(MEND_SHARED_DIR) / "lockheed";
  return std::filesystem::is_directory(dir) ? dir : std::filesystem::path{};
}

std::filesystem::path brandimarte_dir() {
  std::filesystem::path dir = std::filesystem::path(MEND_SHARED_DIR) / "fjsp" / "brandimarte";
  return std::filesystem::is_directory(dir) ? dir : std::filesystem::path{};
}

std::filesystem::path source_dir() { return MEND_SOURCE_DIR; }

namespace {
std::string read_all(int fd) {
  std::string out;
  std::array<char, 65536> buffer{};
  for (;;) {
    ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n <= 0) break;
    out.append(buffer.data(), static_cast<std::size_t>(n));
  }
  return out;
}
}  // namespace

RunResult run_mend(const std::vector<std::string>& args, const std::string& stdin_text, const RunSetup& setup) {
  TempDir tmp;
  auto in_path = tmp.file("stdin", stdin_text);
  auto out_path = tmp.path / "stdout";
  auto err_path = tmp.path / "stderr";
  std::vector<std::string> argv_strings{MEND_BINARY};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : argv_strings) argv.push_back(s.data());
  argv.push_back(nullptr);

  pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    int in = ::open(in_path.c_str(), O_RDONLY);
    int out = setup.stdout_file.empty() ? ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600)
                                        : ::open(setup.stdout_file.c_str(), O_WRONLY);
    int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(err, 2);
    for (const char* name : {"OPENAI_BASE_URL", "OPENAI_API_KEY", "MEND_LLM_MODEL", "MEND_LLM_CONSTRAINT",
                             "MEND_LLM_TIMEOUT", "MEND_LLM_RETRIES"})
      ::unsetenv(name);
    for (const auto& [name, value] : setup.environment) ::setenv(name.c_str(), value.c_str(), 1);
    if (setup.file_size_limit > 0) {
      const rlimit limit{setup.file_size_limit, setup.file_size_limit};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
#ifndef MEND_SANITIZED
    if (setup.address_space_limit > 0) {
      const rlimit limit{setup.address_space_limit, setup.address_space_limit};
      ::setrlimit(RLIMIT_AS, &limit);
    }
#endif
    if (!setup.working_directory.empty() && ::chdir(setup.working_directory.c_str()) != 0) ::_exit(126);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  if (setup.kill_after_s > 0) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(setup.kill_after_s);
    while (::wait4(pid, &status, WNOHANG, &usage) == 0) {
      if (std::chrono::steady_clock::now() >= deadline) {
        ::kill(pid, setup.kill_signal);
        ::wait4(pid, &status, 0, &usage);
        break;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  } else {
    ::wait4(pid, &status, 0, &usage);
  }
  RunResult result;
  result.peak_rss_kib = usage.ru_maxrss;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  int fd = ::open(out_path.c_str(), O_RDONLY);
  result.out = read_all(fd);
  ::close(fd);
  fd = ::open(err_path.c_str(), O_RDONLY);
  result.err = read_all(fd);
  ::close(fd);
  return result;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<std::string> files_below(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (!e.is_directory()) out.push_back(e.path().lexically_relative(dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

TempDir::TempDir() {
  std::random_device rd;
  path = std::filesystem::temp_directory_path() / ("mend-test-" + std::to_string(::getpid()) + "-" +
                                                   std::to_string(rd()));
  std::filesystem::create_directories(path);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

std::filesystem::path TempDir::file(const std::string& name, const std::string& content) const {
  auto p = path / name;
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

}  // namespace mend::test
