// The server says which routes it has, as registered (what docs/openapi.yaml is checked against).
#include <mend/serve/http_server.hpp>

#include <gtest/gtest.h>

TEST(ServerRoutes, ListsEachMethodAndPatternInTheOrderRegistered) {
  mend::serve::http::Server server;
  EXPECT_TRUE(server.routes().empty());
  server.Get("/api/status", [](const mend::serve::http::Request&, mend::serve::http::Response&) {});
  server.Post(R"(/api/reviews/(\d+)/(approve|reject))", [](const mend::serve::http::Request&, mend::serve::http::Response&) {});
  const auto routes = server.routes();
  ASSERT_EQ(routes.size(), 2u);
  EXPECT_EQ(routes[0].method, "GET");
  EXPECT_EQ(routes[0].pattern, "/api/status");
  EXPECT_EQ(routes[1].method, "POST");
  EXPECT_EQ(routes[1].pattern, R"(/api/reviews/(\d+)/(approve|reject))");
}
