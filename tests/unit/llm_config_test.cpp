// The LLM configuration from the environment and the command-line overrides.
#include <mend/llm/config.hpp>

#include <gtest/gtest.h>

#include <map>

namespace mend::llm {
namespace {

Environment env(std::map<std::string, std::string> values) {
  return [values = std::move(values)](std::string_view name) -> std::optional<std::string> {
    const auto it = values.find(std::string(name));
    if (it == values.end()) return std::nullopt;
    return it->second;
  };
}

TEST(LlmConfig, NothingSetMeansNoLlm) {
  const auto config = configure({}, env({}));
  ASSERT_TRUE(config.has_value());
  EXPECT_FALSE(config->has_value());
  EXPECT_NE(not_configured_message().find("case-based"), std::string::npos);
}

TEST(LlmConfig, KeyAloneMeansOpenAI) {
  const auto config = configure({}, env({{"OPENAI_API_KEY", "sk-abc"}, {"MEND_LLM_MODEL", "gpt-4o-mini"}}));
  ASSERT_TRUE(config.has_value() && config->has_value());
  EXPECT_EQ((*config)->base_url, "https://api.openai.com/v1");
  EXPECT_EQ((*config)->endpoint(), "https://api.openai.com/v1/chat/completions");
  EXPECT_EQ((*config)->model, "gpt-4o-mini");
  EXPECT_EQ((*config)->api_key.reveal(), "sk-abc");
  EXPECT_EQ((*config)->describe(), "model gpt-4o-mini at https://api.openai.com/v1 (key set)");
}

TEST(LlmConfig, OptionsWinOverTheEnvironment) {
  const auto config = configure({.url = "http://127.0.0.1:8080/", .model = "qwen"},
                                env({{"OPENAI_BASE_URL", "http://elsewhere:1/v1"}, {"MEND_LLM_MODEL", "other"}}));
  ASSERT_TRUE(config.has_value() && config->has_value());
  EXPECT_EQ((*config)->base_url, "http://127.0.0.1:8080/v1");  // a bare address gets the /v1 routes
  EXPECT_EQ((*config)->model, "qwen");
  EXPECT_TRUE((*config)->api_key.empty());
  EXPECT_EQ((*config)->describe(), "model qwen at http://127.0.0.1:8080/v1 (no key)");
}

TEST(LlmConfig, BaseUrlWithAPathIsKept) {
  const auto config = configure({}, env({{"OPENAI_BASE_URL", "http://localhost:11434/v1/"}, {"MEND_LLM_MODEL", "llama3"}}));
  ASSERT_TRUE(config.has_value() && config->has_value());
  EXPECT_EQ((*config)->endpoint(), "http://localhost:11434/v1/chat/completions");
}

TEST(LlmConfig, CredentialsInTheUrlAreNotDescribed) {
  const auto config = configure({.url = "https://user:hunter2@llm.example/v1", .model = "m"}, env({}));
  ASSERT_TRUE(config.has_value() && config->has_value());
  EXPECT_EQ((*config)->describe(), "model m at https://llm.example/v1 (no key)");
}

TEST(LlmConfig, TuningVariables) {
  const auto config = configure({}, env({{"OPENAI_BASE_URL", "http://127.0.0.1:8000/v1"},
                                         {"MEND_LLM_MODEL", "m"},
                                         {"MEND_LLM_CONSTRAINT", "structured-outputs"},
                                         {"MEND_LLM_TIMEOUT", "30"},
                                         {"MEND_LLM_RETRIES", "0"}}));
  ASSERT_TRUE(config.has_value() && config->has_value());
  EXPECT_EQ((*config)->constraint, Constraint::structured_outputs);
  EXPECT_EQ((*config)->request_timeout, std::chrono::seconds(30));
  EXPECT_EQ((*config)->max_retries, 0);
}

TEST(LlmConfig, MistakesNameTheVariableAndTheFix) {
  struct Case {
    Overrides overrides;
    std::map<std::string, std::string> vars;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{}, {{"OPENAI_BASE_URL", "ftp://host/v1"}, {"MEND_LLM_MODEL", "m"}}, "OPENAI_BASE_URL is not an http"},
      {{.url = "localhost:8080"}, {{"MEND_LLM_MODEL", "m"}}, "--llm-url is not an http"},
      {{.url = "http:///v1"}, {{"MEND_LLM_MODEL", "m"}}, "--llm-url is not an http"},
      {{}, {{"OPENAI_BASE_URL", "http://host /v1"}, {"MEND_LLM_MODEL", "m"}}, "OPENAI_BASE_URL holds a space at byte 12"},
      {{}, {{"OPENAI_API_KEY", "sk-x"}}, "no model is named"},
      {{}, {{"OPENAI_BASE_URL", "http://h/v1"}, {"MEND_LLM_MODEL", "m"}, {"MEND_LLM_CONSTRAINT", "gbnf"}},
       "MEND_LLM_CONSTRAINT is not one of"},
      {{}, {{"OPENAI_BASE_URL", "http://h/v1"}, {"MEND_LLM_MODEL", "m"}, {"MEND_LLM_TIMEOUT", "0"}},
       "MEND_LLM_TIMEOUT is not a whole number in 1..86400"},
      {{}, {{"OPENAI_BASE_URL", "http://h/v1"}, {"MEND_LLM_MODEL", "m"}, {"MEND_LLM_RETRIES", "3x"}},
       "MEND_LLM_RETRIES is not a whole number"},
  };
  for (const Case& c : cases) {
    const auto config = configure(c.overrides, env(c.vars));
    ASSERT_FALSE(config.has_value()) << c.says;
    EXPECT_NE(config.error().message.find(c.says), std::string::npos) << config.error().message;
    ASSERT_EQ(config.error().details.items.size(), 1u);
    EXPECT_FALSE(config.error().details.items[0].hint.empty());
    EXPECT_EQ(config.error().kind, model::ErrorKind::unreadable);
  }
  // The key is never part of a configuration message.
  const auto config = configure({}, env({{"OPENAI_API_KEY", "sk-secret-123"}}));
  ASSERT_FALSE(config.has_value());
  EXPECT_EQ(config.error().str().find("sk-secret-123"), std::string::npos);
}

// A key, model or URL with a CR, LF or other control character would add header lines to the request (or
// break its body): each is refused naming the variable, the character and its place, and never the key.
TEST(LlmConfig, ControlCharactersAreRefusedNamingTheVariable) {
  struct Case {
    Overrides overrides;
    std::map<std::string, std::string> vars;
    std::string says;
  };
  const std::string key_tail = "secret-tail-77";
  const std::vector<Case> cases = {
      {{}, {{"OPENAI_API_KEY", "sk-a\r\nX-Injected: " + key_tail}, {"MEND_LLM_MODEL", "m"}},
       "OPENAI_API_KEY holds a carriage return (CR) at byte 5; it is not sent"},
      {{}, {{"OPENAI_API_KEY", "sk-a\n" + key_tail}, {"MEND_LLM_MODEL", "m"}},
       "OPENAI_API_KEY holds a line feed (LF) at byte 5"},
      {{}, {{"OPENAI_API_KEY", "sk-a " + key_tail}, {"MEND_LLM_MODEL", "m"}}, "OPENAI_API_KEY holds a space at byte 5"},
      {{}, {{"OPENAI_API_KEY", "sk-a\x7f" + key_tail}, {"MEND_LLM_MODEL", "m"}},
       "OPENAI_API_KEY holds the control character 0x7f at byte 5"},
      {{}, {{"OPENAI_BASE_URL", "http://h/v1"}, {"MEND_LLM_MODEL", "m\r\nX: y"}},
       "MEND_LLM_MODEL holds a carriage return (CR) at byte 2"},
      {{.model = "m\tx"}, {{"OPENAI_BASE_URL", "http://h/v1"}}, "--llm-model holds a tab at byte 2"},
      {{}, {{"OPENAI_BASE_URL", "http://h/v1\r\nX: y"}, {"MEND_LLM_MODEL", "m"}},
       "OPENAI_BASE_URL holds a carriage return (CR) at byte 12"},
  };
  for (const Case& c : cases) {
    const auto config = configure(c.overrides, env(c.vars));
    ASSERT_FALSE(config.has_value()) << c.says;
    EXPECT_NE(config.error().message.find(c.says), std::string::npos) << config.error().message;
    EXPECT_EQ(config.error().str().find(key_tail), std::string::npos) << config.error().str();
    ASSERT_EQ(config.error().details.items.size(), 1u);
    EXPECT_FALSE(config.error().details.items[0].hint.empty());
  }
  // A model name may hold spaces (only the key may not).
  const auto config = configure({}, env({{"OPENAI_BASE_URL", "http://h/v1"}, {"MEND_LLM_MODEL", "my model"}}));
  ASSERT_TRUE(config.has_value() && config->has_value());
}

TEST(LlmConfig, RedactReplacesEveryOccurrence) {
  const Secret key("sk-1");
  EXPECT_EQ(key.redact("a sk-1 b sk-1"), "a [redacted] b [redacted]");
  EXPECT_EQ(Secret().redact("unchanged"), "unchanged");
}

}  // namespace
}  // namespace mend::llm
