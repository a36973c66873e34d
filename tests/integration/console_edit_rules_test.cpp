// One set of edit rules (usecase::check_edit) for the console and `mend review edit`: an edit whose code names no
// contingency answers the edited entry's (before, the command line stored it with none, and the console gave
// it the review's); an edit that does not validate is refused with its findings and the file named.
#include "run_support.hpp"

using namespace mend::test;

namespace {

// The handlebar procedure of the seed set, changed (a longer alignment), without its header lines.
const std::string bare_edit =
    "def recovery_handlebar_misaligned():\n"
    "    toolset.add_node(planning_node, \"recovery-handlebar_misaligned\", \"sequential\")\n"
    "    toolset.add_node(\"recovery-handlebar_misaligned\", \"recovery-move_away_handlebar\", \"atomic\", agent=\"arm_K1\", duration=3)\n"
    "    toolset.add_node(\"recovery-handlebar_misaligned\", \"recovery-align_handlebar\", \"atomic\", agent=\"tech_K\", duration=12)\n"
    "    toolset.add_node(\"recovery-handlebar_misaligned\", \"recovery-reattempt_handlebar_mount\", \"atomic\", agent=\"arm_K1\", duration=10)\n";

long long handlebar_entry(const std::filesystem::path& repo) {
  auto listed = run_mend({"review", "list", "--status", "approved", "--json", "--repo", repo.string()});
  const auto j = nlohmann::json::parse(listed.out, nullptr, false);
  for (const auto& e : j.value("entries", nlohmann::json::array()))
    if (e.at("contingency").at("name") == "handlebar misaligned") return e.at("id").get<long long>();
  ADD_FAILURE() << "no handlebar entry: " << listed.out;
  return 0;
}

}  // namespace

TEST(ConsoleEditRules, AnEditWithoutAContingencyAnswersTheEditedEntrysInTheCommandLineToo) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  seed_repository(repo);
  const long long id = handlebar_entry(repo);
  const auto file = dir.file("edit.py", bare_edit);
  for (const bool with_cell : {false, true}) {
    std::vector<std::string> args{"review", "edit", std::to_string(id), file.string(), "--json", "--repo", repo.string()};
    if (with_cell) args.insert(args.end(), {"--cell", example("atv.yaml")});
    auto r = run_mend(args);
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("entry").at("contingency").at("name"), "handlebar misaligned") << j.dump(2);
    EXPECT_EQ(j.at("entry").at("contingency").at("failed"), "K_mount_handlebar") << j.dump(2);
    EXPECT_EQ(j.at("entry").at("edits"), id);
  }
}

TEST(ConsoleEditRules, AnEditThatDoesNotValidateIsRefusedWithItsFindings) {
  TempDir dir;
  const auto repo = dir.path / "mend.db";
  seed_repository(repo);
  const long long id = handlebar_entry(repo);
  std::string broken = bare_edit;
  broken.replace(broken.find("tech_K"), 6, "tech_Z9");
  const auto file = dir.file("edit.py", broken);
  auto r = run_mend({"review", "edit", std::to_string(id), file.string(), "--cell", example("atv.yaml"), "--json",
                     "--repo", repo.string()});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "the edit does not validate against cell 'atv_line'; nothing was stored")) << r.out;
  EXPECT_TRUE(contains(r.out, "tech_Z9")) << r.out;
  auto proposed = run_mend({"review", "list", "--json", "--repo", repo.string()});
  EXPECT_FALSE(contains(proposed.out, "\"edits\"")) << "nothing was stored: " << proposed.out;
}
