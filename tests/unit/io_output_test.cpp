// io::write_outputs: the target is replaced only by a complete, synced file; inputs are never replaced.
#include "test_support.hpp"

#include <mend/io/output.hpp>

#include <sys/stat.h>

namespace {
using namespace mend;
using test::TempDir;
namespace fs = std::filesystem;


TEST(IoOutput, ReplacesTheTargetKeepingItsPermissionsAndLeavesNoTemporary) {
  TempDir dir;
  const fs::path target = dir.file("out.yaml", "previous\n");
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  auto written = io::write_outputs({{target, "new\n"}, {dir.path / "fresh.json", "{}"}}, {});
  ASSERT_TRUE(written) << written.error().str();
  EXPECT_EQ(test::read_file(target), "new\n");
  EXPECT_EQ(test::read_file(dir.path / "fresh.json"), "{}");
  EXPECT_EQ(fs::status(target).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(test::files_below(dir.path), (std::vector<std::string>{"fresh.json", "out.yaml"}));
}

TEST(IoOutput, RefusesAnInputUnderAnyNameAndWritesNothing) {
  TempDir dir;
  const fs::path input = dir.file("cell.yaml", "mend: 1\n");
  fs::create_hard_link(input, dir.path / "hard.yaml");
  fs::create_symlink(input, dir.path / "soft.yaml");
  for (const fs::path& out : {input, dir.path / "." / "cell.yaml", dir.path / "hard.yaml", dir.path / "soft.yaml"}) {
    auto written = io::write_outputs({{dir.path / "first.json", "{}"}, {out, "replaced"}}, {"-", "", input});
    ASSERT_FALSE(written) << out;
    EXPECT_EQ(written.error().kind, model::ErrorKind::unwritable);
    EXPECT_EQ(written.error().details.items.at(0).code, "output-is-input");
    // Both files are named: the output as given and the input it would replace.
    EXPECT_NE(written.error().message.find("'" + out.string() + "'"), std::string::npos) << written.error().message;
    EXPECT_NE(written.error().message.find("the input '" + input.string() + "'"), std::string::npos)
        << written.error().message;
    EXPECT_EQ(test::read_file(input), "mend: 1\n");
    EXPECT_FALSE(fs::exists(dir.path / "first.json")) << "an output was written before the refusal";
  }
}

TEST(IoOutput, RefusesTwoOutputsNamingOneFileAndADirectory) {
  TempDir dir;
  auto twice = io::write_outputs({{dir.path / "a.json", "1"}, {dir.path / "." / "a.json", "2"}}, {});
  ASSERT_FALSE(twice);
  EXPECT_EQ(twice.error().details.items.at(0).code, "outputs-collide");
  EXPECT_FALSE(fs::exists(dir.path / "a.json"));
  auto folder = io::write_outputs({{dir.path, "x"}}, {});
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.error().details.items.at(0).code, "output-is-directory");
}

TEST(IoOutput, WritesThroughASymbolicLinkAndKeepsTheLink) {
  TempDir dir;
  const fs::path real = dir.file("real.txt", "old");
  fs::create_symlink(real, dir.path / "link.txt");
  ASSERT_TRUE(io::write_outputs({{dir.path / "link.txt", "new"}}, {}));
  EXPECT_TRUE(fs::is_symlink(dir.path / "link.txt"));
  EXPECT_EQ(test::read_file(real), "new");
}

TEST(IoOutput, AMissingFolderIsReportedWithTheFolder) {
  TempDir dir;
  auto written = io::write_outputs({{dir.path / "no" / "such" / "x.json", "{}"}}, {});
  ASSERT_FALSE(written);
  EXPECT_EQ(written.error().kind, model::ErrorKind::unwritable);
  EXPECT_NE(written.error().message.find("cannot create a file in '" + (dir.path / "no" / "such").string() + "'"),
            std::string::npos)
      << written.error().message;
}

TEST(IoOutput, ADeviceIsWrittenInPlaceNeverReplaced) {
  // A device may be an input too (/dev/stdin and /dev/stdout on one terminal): only files are compared.
  ASSERT_TRUE(io::write_outputs({{"/dev/null", "discarded"}}, {"/dev/null"}));
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null was replaced by a file";
  auto full = io::write_outputs({{"/dev/full", "x"}}, {});
  ASSERT_FALSE(full);
  EXPECT_NE(full.error().message.find("No space left on device"), std::string::npos) << full.error().message;
}

TEST(IoOutput, NamesFromDataBecomeStemsThatStayInTheirFolder) {
  EXPECT_EQ(io::file_stem_of("atv_cell-2.v1"), "atv_cell-2.v1");
  EXPECT_EQ(io::file_stem_of("../../x"), "_.._x");
  EXPECT_EQ(io::file_stem_of("/etc/passwd"), "_etc_passwd");
  EXPECT_EQ(io::file_stem_of(std::string("a\0b c", 5)), "a_b_c");
  EXPECT_EQ(io::file_stem_of(".."), "");
  EXPECT_EQ(io::file_stem_of(".hidden"), "hidden");
  EXPECT_EQ(io::file_stem_of("zelle_größe"), "zelle_größe");
  for (std::string_view bad : {"", ".", "..", "../x", "a/b", "/abs", "a\\b", "new\nline"})
    EXPECT_NE(io::unsafe_stem(bad), "") << bad;
  EXPECT_NE(io::unsafe_stem(std::string_view("a\0b", 3)), "");
  EXPECT_EQ(io::unsafe_stem("toy"), "");
  EXPECT_EQ(io::unsafe_stem("_.._x"), "");
}

}  // namespace
