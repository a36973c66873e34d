// Console tokens: the file's lines read with located errors that never show a secret; authentication and
// what each role may do.
#include <mend/serve/access.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

using namespace mend::serve;

TEST(ConsoleAccess, TokenLinesAreReadAndBadOnesNamedWithoutTheirSecret) {
  auto ok = parse_tokens("# who may use the console\nexpert erin 0123456789abcdef01\n\nviewer vera fedcba9876543210ff\n",
                         "tokens.txt");
  ASSERT_TRUE(ok) << ok.error().str();
  ASSERT_EQ(ok->size(), 2u);
  EXPECT_EQ((*ok)[0].role, Role::expert);
  EXPECT_EQ((*ok)[0].name, "erin");
  auto bad = parse_tokens("admin al 0123456789abcdef01\nexpert erin short\nviewer vera\n"
                          "viewer v1 same-secret-0123456789\nviewer v2 same-secret-0123456789\n",
                          "tokens.txt");
  ASSERT_FALSE(bad);
  const std::string text = bad.error().str();
  for (const char* part : {"tokens.txt:1:1: error: the role 'admin' is not one of viewer, operator, expert",
                           "tokens.txt:2:1: error: the secret of erin is shorter than 16 characters",
                           "tokens.txt:3:1: error: a token line has three words", "tokens.txt:5:1: error: v2 has the same secret as v1"})
    EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
  EXPECT_EQ(text.find("same-secret"), std::string::npos) << "a secret never appears in a message";
  EXPECT_EQ(text.find("0123456789abcdef01"), std::string::npos);
  EXPECT_FALSE(parse_tokens("# nothing\n", "env"));
}

TEST(ConsoleAccess, OnlyTheWholeSecretAuthenticatesAndRolesAreKept) {
  auto tokens = parse_tokens("operator otto 0123456789abcdef01\nexpert erin abcdefabcdefabcdef\n", "t");
  ASSERT_TRUE(tokens);
  EXPECT_EQ(authenticate(*tokens, "0123456789abcdef01")->name, "otto");
  EXPECT_EQ(authenticate(*tokens, "abcdefabcdefabcdef")->name, "erin");
  EXPECT_EQ(authenticate(*tokens, "0123456789abcdef0"), nullptr) << "a prefix is not the secret";
  EXPECT_EQ(authenticate(*tokens, "0123456789abcdef012"), nullptr);
  EXPECT_EQ(authenticate(*tokens, ""), nullptr);
  EXPECT_TRUE(allows(Role::expert, Role::viewer));
  EXPECT_TRUE(allows(Role::operator_, Role::operator_));
  EXPECT_FALSE(allows(Role::viewer, Role::operator_));
  EXPECT_FALSE(allows(Role::operator_, Role::expert));
  EXPECT_FALSE(allows(Role::expert, Role::operator_));
}

TEST(ConsoleAccess, ATokenFileOthersMayReadOrWriteIsExposed) {
  namespace fs = std::filesystem;
  const fs::path file = fs::temp_directory_path() / ("mend-tokens-" + std::to_string(::getpid()) + ".txt");
  std::ofstream(file) << "expert erin 0123456789abcdef01\n";
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_FALSE(exposed_token_file(file)) << "private";
  for (const auto shared : {fs::perms::others_read, fs::perms::group_read, fs::perms::others_write}) {
    fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | shared);
    const auto problem = exposed_token_file(file);
    ASSERT_TRUE(problem);
    EXPECT_NE(problem->message.find("chmod 600 " + file.string()), std::string::npos) << problem->message;
  }
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_NE(exposed_token_file(file)->message.find("(mode 0640)"), std::string::npos);
  fs::remove(file);
  EXPECT_FALSE(exposed_token_file("/dev/stdin")) << "not a regular file";
}
