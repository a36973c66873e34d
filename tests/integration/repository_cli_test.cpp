// `mend repo ...` and `mend review ...` end to end: the seed set imported in one command, search, the
// review cycle with an edit, and bad input that leaves the repository as it was.
#include "cli_support.hpp"

#include <cstdlib>

using namespace mend::test;

namespace {

std::string atv() { return (source_dir() / "examples/cells/atv.yaml").string(); }
std::string screw_cell() { return (source_dir() / "examples/procedures/screw_cell.yaml").string(); }
std::string seeds() { return (source_dir() / "examples/repository").string(); }

// Runs mend with --repo FILE appended.
RunResult run_repo(const std::filesystem::path& repo, std::vector<std::string> args, const std::string& input = {}) {
  args.insert(args.end(), {"--repo", repo.string()});
  return run_mend(args, input);
}

// The seed set, approved, in a fresh repository.
void import_seeds(const std::filesystem::path& repo) {
  auto r = run_repo(repo, {"repo", "import", seeds(), "--cell", atv(), "--cell", screw_cell(), "--approve",
                           "--reviewer", "seed-test", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
}

std::size_t entry_count(const std::filesystem::path& repo, const std::string& status) {
  auto r = run_repo(repo, {"review", "list", "--status", status, "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  auto j = parse_json(r);
  return j ? j->at("entries").size() : 0;
}

}  // namespace

TEST(RepositoryCli, TheSeedSetImportsInOneCommandAndOnlyOnce) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  auto r = run_repo(repo, {"repo", "import", seeds(), "--cell", atv(), "--cell", screw_cell(), "--approve",
                           "--reviewer", "seed-test", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  EXPECT_EQ(j.at("imported"), 16);
  EXPECT_EQ(j.at("already_stored"), 0);
  for (const auto& p : j.at("procedures")) {
    EXPECT_EQ(p.at("status"), "approved") << p;
    EXPECT_EQ(p.at("source"), "seed") << p;
  }
  EXPECT_EQ(entry_count(repo, "approved"), 16u);
  // Again: nothing new.
  r = run_repo(repo, {"repo", "import", seeds(), "--cell", atv(), "--cell", screw_cell(), "--approve", "--reviewer", "x"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "0 procedure(s) stored as approved, 16 already stored, from 16 file(s)")) << r.out;
  EXPECT_EQ(entry_count(repo, "all"), 16u);
  // The review is recorded.
  r = run_repo(repo, {"repo", "show", "1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  MEND_ASSERT_JSON(shown, parse_json(r));
  EXPECT_EQ(shown.at("entry").at("review").at("reviewer"), "seed-test");
  EXPECT_TRUE(contains(shown["entry"]["review"].at("reason").get<std::string>(), "imported from ")) << shown;
}

TEST(RepositoryCli, SearchFindsTheSeedForAContingencyFile) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  import_seeds(repo);
  auto r = run_repo(repo, {"repo", "search", "--contingency",
                           (source_dir() / "examples/scenarios/atv_engine_leak/contingency.yaml").string(), "--cell",
                           atv(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(j, parse_json(r));
  const auto& matches = j.at("searches").at(0).at("matches");
  ASSERT_EQ(matches.size(), 3u);
  EXPECT_EQ(matches[0].at("entry").at("name"), "recovery_engine_leak");
  EXPECT_EQ(matches[0].at("same_category"), true);
  EXPECT_EQ(matches[0].at("text"), 1.0);
  // Words alone, in text.
  r = run_repo(repo, {"repo", "search", "screw", "not", "found", "--cell", screw_cell(), "--category", "part", "-k", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "search for \"screw not found\" (part) in cell screw_cell: 2 approved procedure(s)")) << r.out;
  EXPECT_TRUE(contains(r.out, "1. entry ")) << r.out;
  const auto first = r.out.find("1. entry ");
  EXPECT_TRUE(r.out.substr(first, r.out.find('\n', first) - first).find("recovery_screw_missing") != std::string::npos) << r.out;
}

TEST(RepositoryCli, ReviewCycleWithAnEdit) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  const auto fig5 = (source_dir() / "examples/procedures/fig5_screw_not_found.py").string();
  auto r = run_repo(repo, {"repo", "import", fig5, "--cell", screw_cell(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(imported, parse_json(r));
  const long long id = imported.at("procedures").at(0).at("entry");
  EXPECT_EQ(imported["procedures"][0].at("status"), "proposed");
  EXPECT_EQ(imported["procedures"][0].at("source"), "human");
  r = run_repo(repo, {"review", "list"});
  EXPECT_TRUE(contains(r.out, "entry " + std::to_string(id) + "  proposed  recovery_screw_not_found")) << r.out;
  EXPECT_TRUE(contains(r.out, "1 proposed entry in ")) << r.out;

  // The reviewer comes from $USER when --reviewer is not given.
  ::setenv("USER", "carol", 1);
  r = run_repo(repo, {"review", "approve", std::to_string(id), "--cell", screw_cell(), "--reason", "as in the paper"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "approved by carol at ")) << r.out;
  r = run_repo(repo, {"review", "reject", std::to_string(id), "--reason", "too late"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "is approved (by carol at")) << r.err;

  // Edit: export, change a duration, propose the edit; approving it supersedes the original.
  r = run_repo(repo, {"repo", "export", "--id", std::to_string(id)});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string text = r.out;
  ASSERT_TRUE(contains(text, "duration=8")) << text;
  text.replace(text.find("duration=8"), 10, "duration=9");
  const auto edited = dir.file("edited.py", text);
  r = run_repo(repo, {"review", "edit", std::to_string(id), edited.string(), "--cell", screw_cell(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  MEND_ASSERT_JSON(edit, parse_json(r));
  const long long edit_id = edit.at("entry").at("id");
  EXPECT_EQ(edit["entry"].at("edits"), id);
  EXPECT_EQ(edit["entry"].at("status"), "proposed");
  r = run_repo(repo, {"review", "approve", std::to_string(edit_id), "--cell", screw_cell(), "--reviewer", "dave"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "it supersedes entry " + std::to_string(id))) << r.out;
  r = run_repo(repo, {"review", "show", std::to_string(id), "--json"});
  MEND_ASSERT_JSON(old, parse_json(r));
  EXPECT_EQ(old.at("entry").at("status"), "superseded");
  EXPECT_EQ(old["entry"].at("superseded_by"), edit_id);
  EXPECT_TRUE(contains(old["entry"].at("code").get<std::string>(), "duration=8"));  // kept as approved
  EXPECT_EQ(old["entry"]["review"].at("reviewer"), "carol");

  // A rejection records its reason; the export of approved entries is a procedure file mend checks.
  const auto collision = (source_dir() / "examples/procedures/fig6_part_collision.py").string();
  r = run_repo(repo, {"repo", "import", collision, "--cell", screw_cell(), "--json"});
  MEND_ASSERT_JSON(second, parse_json(r));
  const long long rejected = second.at("procedures").at(0).at("entry");
  r = run_repo(repo, {"review", "reject", std::to_string(rejected), "--reviewer", "erin", "--reason", "no stop first"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(entry_count(repo, "rejected"), 1u);
  r = run_repo(repo, {"repo", "export"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto exported = dir.file("approved.py", r.out);
  r = run_mend({"procedure", "check", exported.string(), "--cell", screw_cell()});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "'recovery_screw_not_found' (5 operations): ok")) << r.out;
  r = run_repo(repo, {"repo", "export", "--status", "all", "--out", (dir.path / "all").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "3 procedure file(s) written")) << r.out;  // two of one name, each its own file
  EXPECT_EQ(files_below(dir.path / "all").size(), 3u);
}

TEST(RepositoryCli, BadInputLeavesTheRepositoryAsItWas) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  // An invalid procedure among good ones: nothing is stored, not even the file is created.
  const auto folder = dir.path / "procedures";
  std::filesystem::create_directories(folder);
  std::filesystem::copy_file(source_dir() / "examples/procedures/fig5_screw_not_found.py", folder / "a.py");
  {
    std::ofstream(folder / "b.py") << "# repository.cell: screw_cell\n"
                                      "def recovery_bad():\n"
                                      "    toolset.add_node(planning_node, 'recovery-x', 'atomic', agent='r9', duration=3)\n";
  }
  auto r = run_repo(repo, {"repo", "import", folder.string(), "--cell", screw_cell(), "--approve", "--reviewer", "x"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "b.py:3:")) << r.err;
  EXPECT_TRUE(contains(r.err, "nothing was imported")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(repo));

  import_seeds(repo);
  const auto before = read_file(repo);
  // A syntax error, an unknown source, a procedure without a cell, a cell not given for approval.
  const auto broken = dir.file("broken.py", "def r():\n    import os\n");
  r = run_repo(repo, {"repo", "import", broken.string(), "--cell", screw_cell()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "broken.py:2:")) << r.err;
  const auto unknown_source = dir.file("source.py", "# repository.source: oracle\n" + read_file(folder / "a.py"));
  r = run_repo(repo, {"repo", "import", unknown_source.string(), "--cell", screw_cell()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "source.py:1:1: error: unknown source 'oracle'")) << r.err;
  r = run_repo(repo, {"repo", "import", (folder / "a.py").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "a.py:6: error: procedure 'recovery_screw_not_found' names no cell")) << r.err;
  r = run_repo(repo, {"repo", "import", (folder / "b.py").string(), "--approve", "--reviewer", "x", "--cell", atv()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "is for cell 'screw_cell', which no --cell names")) << r.err;
  EXPECT_EQ(entry_count(repo, "all"), 16u);

  // Reviews of entries that do not exist or are not proposed, against the wrong cell.
  r = run_repo(repo, {"review", "approve", "999", "--cell", atv(), "--reviewer", "x"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "no entry 999")) << r.err;
  r = run_repo(repo, {"review", "approve", "1", "--cell", atv(), "--reviewer", "x"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  r = run_repo(repo, {"review", "reject", "1", "--reviewer", "x"});
  EXPECT_EQ(r.exit_code, 2) << r.err;  // --reason is required
  r = run_repo(repo, {"repo", "show", "0"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  // An edit that does not validate is not stored.
  r = run_repo(repo, {"review", "edit", "1", (folder / "b.py").string(), "--cell", screw_cell()});
  EXPECT_NE(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(entry_count(repo, "all"), 16u);
  EXPECT_EQ(entry_count(repo, "proposed"), 0u);

  // A repository that is not there is not created by reading commands.
  r = run_mend({"review", "list", "--repo", (dir.path / "typo.db").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "typo.db: error: no repository here")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path / "typo.db"));
  // A file that is not a repository is refused and left alone.
  const auto text = dir.file("notes.txt", std::string(200, 'x'));
  r = run_mend({"repo", "show", "1", "--repo", text.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(read_file(text), std::string(200, 'x'));
}

TEST(RepositoryCli, TheRepositoryFileComesFromTheEnvironment) {
  TempDir dir;
  const auto repo = dir.path / "from_env.db";
  ::setenv("MEND_REPO", repo.c_str(), 1);
  auto r = run_mend({"repo", "import", seeds(), "--cell", atv(), "--cell", screw_cell()});
  ::unsetenv("MEND_REPO");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(std::filesystem::exists(repo));
  EXPECT_EQ(entry_count(repo, "proposed"), 16u);
}
