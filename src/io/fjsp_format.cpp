// The flexible job-shop (FJSP) text format of the public benchmark sets (Brandimarte; Hurink, Jurisch and
// Thole; Dauzère-Pérès and Paulli; Behnke and Geiger; Fattahi et al.), read into a cell: each job a sequential
// node of its operations, each operation an atomic task whose capable agents are its machines, under a
// parallel root (docs/cell-format.md).
#include "cell_formats.hpp"

#include <mend/model/number.hpp>

#include <charconv>
#include <cmath>
#include <optional>

namespace mend::io::detail {
namespace {

using model::NodeId;
using model::NodeKind;
using model::SourceMark;

// More machines than any published instance by far; the cap keeps a typing error from creating millions of agents.
constexpr long long max_machines = 100'000;

struct Token {
  std::string_view text;
  int column = 0;
};

struct Line {
  int number = 0;
  int end_column = 1;  // just after the last character, where a missing number is reported
  std::vector<Token> tokens;
};

// The lines that hold something, split into their words (spaces and tabs separate; a line may end in \r\n).
std::vector<Line> lines_of(std::string_view text) {
  std::vector<Line> lines;
  int number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view content = text.substr(start, end - start);
    if (content.ends_with('\r')) content.remove_suffix(1);
    ++number;
    Line line{number, static_cast<int>(content.size()) + 1, {}};
    std::size_t i = 0;
    while (i < content.size()) {
      if (content[i] == ' ' || content[i] == '\t') {
        ++i;
        continue;
      }
      const std::size_t word = i;
      while (i < content.size() && content[i] != ' ' && content[i] != '\t') ++i;
      line.tokens.push_back({content.substr(word, i - word), static_cast<int>(word) + 1});
    }
    if (!line.tokens.empty()) lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

// One machine able to do an operation, as the file writes it.
struct Option {
  long long machine = 0;
  double duration = 0;
  SourceMark mark;
};

struct Operation {
  std::vector<Option> options;
  SourceMark mark;
};

struct Job {
  std::vector<Operation> operations;
  SourceMark mark;
};

// Reads the file line by line; the first problem of a line ends that line's reading (what follows cannot be
// told apart from it), the other lines are still read so that one run lists every broken line.
class FjspReader {
 public:
  FjspReader(Reading& r, const std::string& file) : r_(r), file_(file) {}

  void read(std::string_view text) {
    const std::vector<Line> lines = lines_of(text);
    if (lines.empty()) {
      fail({file_, 1, 1}, "the file is empty: an FJSP file starts with the line 'jobs machines'",
           "write the header line, then one line per job");
      return;
    }
    if (!read_header(lines.front())) return;
    std::size_t next = 1;
    for (long long j = 0; j < jobs_; ++j, ++next) {
      if (next == lines.size()) {
        const Line& last = lines.back();
        fail({file_, last.number + 1, 1},
             "the header announces " + std::to_string(jobs_) + " jobs but the file ends after " +
                 (j == 0 ? std::string("the header") : "job " + std::to_string(j)),
             "add the missing job lines (one per job), or set the job count at " + file_ + ":" +
                 std::to_string(lines.front().number) + ":" + std::to_string(lines.front().tokens[0].column) +
                 " to " + std::to_string(j));
        return;
      }
      read_job(lines[next], static_cast<int>(j) + 1);
    }
    if (next < lines.size()) {
      const Line& extra = lines[next];
      fail(at(extra, extra.tokens.front()),
           "text after the last of the " + std::to_string(jobs_) + " jobs the header announces: '" +
               model::excerpt(extra.tokens.front().text) + "'",
           "remove the extra lines, or raise the job count on the header line to the number of job lines");
    }
  }

  // The cell, once the file read without a problem.
  void build(const std::string& name) {
    if (r_.diagnostics.has_errors()) return;
    // The classic files number machines from 1, some published copies from 0: a machine 0 says the latter,
    // a machine numbered `machines` the former; a file that uses neither reads the same either way.
    const long long first = zero_ ? 0 : 1;
    if (zero_ && top_) {
      fail(top_->mark,
           "machine " + std::to_string(top_->machine) + " cannot be: this file also names machine 0 (at " +
               zero_->mark.str() + "), and " + std::to_string(machines_) +
               " machines are numbered either 0 to " + std::to_string(machines_ - 1) + " or 1 to " +
               std::to_string(machines_),
           "number the machines of the whole file one way");
      return;
    }
    model::Cell& cell = r_.cell;
    cell.name = name;
    for (long long m = 0; m < machines_; ++m)
      cell.add_agent({"m" + std::to_string(first + m), model::AgentKind::robot, std::nullopt,
                      model::AgentState::available, header_mark_});
    const NodeId root = cell.add_node("jobs", NodeKind::parallel, NodeId{});
    cell.node(root).mark = header_mark_;
    for (std::size_t j = 0; j < jobs_read_.size(); ++j) {
      const std::string job_name = "j" + std::to_string(j + 1);
      const NodeId job = cell.add_node(job_name, NodeKind::sequential, root);
      cell.node(job).mark = jobs_read_[j].mark;
      for (std::size_t o = 0; o < jobs_read_[j].operations.size(); ++o) {
        const Operation& operation = jobs_read_[j].operations[o];
        const NodeId task = cell.add_node(job_name + "_op" + std::to_string(o + 1), NodeKind::atomic, job);
        cell.node(task).mark = operation.mark;
        for (const Option& option : operation.options)
          cell.node(task).capabilities.push_back({model::AgentId(static_cast<std::size_t>(option.machine - first)),
                                                  model::Duration::fixed(option.duration), option.mark});
      }
    }
  }

 private:
  SourceMark at(const Line& line, const Token& token) const { return {file_, line.number, token.column}; }

  void fail(SourceMark mark, std::string message, std::string hint) {
    r_.diagnostics.error("fjsp-format", std::move(message), std::move(mark), {}, std::move(hint));
    r_.unreadable = true;
  }

  // A whole number in [low, high] (high: the largest the format allows here); reports and returns nullopt otherwise.
  std::optional<long long> whole(const Line& line, const Token& token, const std::string& what, long long low,
                                 long long high, const std::string& range_hint) {
    long long value = 0;
    const auto [end, ec] = std::from_chars(token.text.data(), token.text.data() + token.text.size(), value);
    if (ec == std::errc::invalid_argument || end != token.text.data() + token.text.size()) {
      fail(at(line, token), what + " is '" + model::excerpt(token.text) + "', which is not a whole number",
           "write " + what + " as digits only");
      return std::nullopt;
    }
    if (ec == std::errc::result_out_of_range || value < low || value > high) {
      fail(at(line, token), what + " is " + model::excerpt(token.text) + ", out of range", range_hint);
      return std::nullopt;
    }
    return value;
  }

  bool read_header(const Line& line) {
    header_mark_ = at(line, line.tokens.front());
    if (line.tokens.size() < 2) {
      fail({file_, line.number, line.end_column}, "the header line has one number; it needs 'jobs machines'",
           "write the number of jobs and the number of machines on the first line");
      return false;
    }
    auto jobs = whole(line, line.tokens[0], "the number of jobs", 1, 1'000'000'000, "give at least one job");
    auto machines = whole(line, line.tokens[1], "the number of machines", 1, max_machines,
                          "give between 1 and " + std::to_string(max_machines) + " machines");
    // Most sets add the average number of machines per operation; it is informative only.
    if (line.tokens.size() >= 3) {
      const Token& average = line.tokens[2];
      double value = 0;
      const auto [end, ec] = std::from_chars(average.text.data(), average.text.data() + average.text.size(), value);
      if (ec != std::errc{} || end != average.text.data() + average.text.size() || !std::isfinite(value) || value < 0) {
        fail(at(line, average),
             "the third number of the header (machines per operation) is '" + model::excerpt(average.text) +
                 "', which is not a number",
             "write a number such as 1.5, or leave it out");
        return false;
      }
    }
    if (line.tokens.size() > 3) {
      fail(at(line, line.tokens[3]), "the header line goes on after its numbers: '" + model::excerpt(line.tokens[3].text) + "'",
           "the header holds 'jobs machines [machines per operation]': remove the rest");
      return false;
    }
    if (!jobs || !machines) return false;
    jobs_ = *jobs;
    machines_ = *machines;
    return true;
  }

  void read_job(const Line& line, int job) {
    const std::string job_name = "job " + std::to_string(job);
    std::size_t cursor = 0;
    // The next number of the line, or a report of where it is missing.
    auto next = [&](const std::string& what, long long low, long long high,
                    const std::string& range_hint) -> std::optional<long long> {
      if (cursor == line.tokens.size()) {
        fail({file_, line.number, line.end_column},
             "the line of " + job_name + " ends where " + what + " should be",
             "complete the line: a job is its number of operations, then per operation the number of machines "
             "and that many pairs 'machine time'");
        return std::nullopt;
      }
      return whole(line, line.tokens[cursor++], what, low, high, range_hint);
    };
    Job read{{}, at(line, line.tokens.front())};
    auto operations = next("the number of operations of " + job_name, 1, 1'000'000'000,
                           "a job has at least one operation");
    if (!operations) return;
    for (long long o = 1; o <= *operations; ++o) {
      const std::string op_name = job_name + ", operation " + std::to_string(o);
      Operation operation{{}, cursor < line.tokens.size() ? at(line, line.tokens[cursor]) : SourceMark{}};
      auto count = next("the number of machines of " + op_name, 1, machines_,
                        "an operation has between 1 and " + std::to_string(machines_) + " machines (the header's count)");
      if (!count) return;
      for (long long k = 0; k < *count; ++k) {
        const std::size_t machine_token = cursor;
        auto machine = next("a machine of " + op_name, 0, machines_,
                            "machines are numbered 1 to " + std::to_string(machines_) + " (or 0 to " +
                                std::to_string(machines_ - 1) + "), as the header counts " +
                                std::to_string(machines_));
        if (!machine) return;
        const SourceMark mark = at(line, line.tokens[machine_token]);
        for (const Option& earlier : operation.options)
          if (earlier.machine == *machine) {
            fail(mark, "machine " + std::to_string(*machine) + " is listed twice for " + op_name + " (first at " +
                           earlier.mark.str() + ")",
                 "list each machine of an operation once");
            return;
          }
        auto time = next("the time of " + op_name + " on machine " + std::to_string(*machine), 1,
                         static_cast<long long>(model::max_time_s),
                         "times are whole numbers from 1 to " + std::to_string(static_cast<long long>(model::max_time_s)));
        if (!time) return;
        operation.options.push_back({*machine, static_cast<double>(*time), mark});
        if (*machine == 0 && !zero_) zero_ = operation.options.back();
        if (*machine == machines_ && !top_) top_ = operation.options.back();
      }
      read.operations.push_back(std::move(operation));
    }
    if (cursor < line.tokens.size()) {
      fail(at(line, line.tokens[cursor]),
           "the line of " + job_name + " goes on after its " + std::to_string(*operations) + " operations: '" +
               model::excerpt(line.tokens[cursor].text) + "'",
           "remove the extra numbers, or correct the operation or machine counts before them");
      return;
    }
    jobs_read_.push_back(std::move(read));
  }

  Reading& r_;
  std::string file_;
  long long jobs_ = 0;
  long long machines_ = 0;
  SourceMark header_mark_;
  std::vector<Job> jobs_read_;
  std::optional<Option> zero_;  // the first machine numbered 0
  std::optional<Option> top_;   // the first machine numbered `machines_`
};

}  // namespace

bool looks_like_fjsp(std::string_view text) {
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') continue;
    return c >= '0' && c <= '9';
  }
  return false;
}

Reading read_fjsp(std::string_view text, const std::filesystem::path& path) {
  Reading r;
  r.files = {path};
  FjspReader reader(r, path.string());
  reader.read(text);
  reader.build(path.stem().string());
  return r;
}

}  // namespace mend::io::detail
