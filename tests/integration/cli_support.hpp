#pragma once
// Helpers shared by the CLI-level tests (tests/integration/cli_*_test.cpp).
#include "test_support.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

namespace mend::test {

inline std::string example(const std::string& name) {
  return (source_dir() / "examples" / "cells" / name).string();
}
inline std::string shared(const std::string& relative) { return (lockheed_dir() / relative).string(); }

// The problem descriptions of the authors' four cells and whether the strict reading accepts them.
struct SharedCell {
  std::string problem;
  bool strict_ok;
};
inline std::vector<SharedCell> shared_cells() {
  return {{"toy/problem_description_toy.yaml", true},
          {"another_atv/problem_description_toy.yaml", true},
          {"atv_paper/problem_description_ATV.yaml", false},
          {"atv_case_study/current_problem_description_ATV.yaml", false}};
}

// Every YAML file under ../shared/lockheed.
inline std::vector<std::filesystem::path> shared_yaml_files() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(lockheed_dir()))
    if (e.is_regular_file() && e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Parses a command's stdout as JSON; nullopt (and a test failure naming the output) when it is not JSON.
inline std::optional<nlohmann::json> parse_json(const RunResult& r) {
  try {
    return nlohmann::json::parse(r.out);
  } catch (const nlohmann::json::exception& e) {
    ADD_FAILURE() << "not JSON (" << e.what() << "):\n" << r.out.substr(0, 4000) << "\nstderr:\n" << r.err.substr(0, 4000);
    return std::nullopt;
  }
}

// `mend [global...] show --json --summary CELL` -> its summary object; nullopt (and a failure) when the command
// fails or its output is not JSON.
inline std::optional<nlohmann::json> summary_of(const std::string& cell, const std::vector<std::string>& global = {}) {
  std::vector<std::string> args = global;
  args.insert(args.end(), {"show", "--json", "--summary", cell});
  RunResult r = run_mend(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  auto j = parse_json(r);
  if (!j || !j->contains("summary")) return std::nullopt;
  return (*j)["summary"];
}

// A file's whole content ("" when it cannot be read).
inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace mend::test

// Declares `nlohmann::json name` from an optional JSON result (parse_json, summary_of) after asserting that
// there is one, so that no test reads a field of output that was not JSON.
#define MEND_ASSERT_JSON(name, optional_json)                   \
  auto name##_result = (optional_json);                         \
  ASSERT_TRUE(name##_result.has_value()) << "no JSON result";   \
  nlohmann::json name = std::move(*name##_result)
