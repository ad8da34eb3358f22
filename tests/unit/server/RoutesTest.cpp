// The OpenAPI document in proto/ and the routes the server serves are the same set.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "proto/EmbeddedDocuments.hpp"
#include "server/RestApi.hpp"

TEST(Routes, OpenApiDocumentsExactlyTheServedRoutes) {
  const auto doc = nlohmann::json::parse(scorpion::proto::openapi_document());
  const std::string base = doc["servers"][0]["url"];
  std::set<std::string> documented, served;
  for (const auto& [path, ops] : doc["paths"].items()) {
    for (const auto& [method, op] : ops.items()) {
      std::string m = method;
      std::transform(m.begin(), m.end(), m.begin(), ::toupper);
      documented.insert(m + " " + base + path);
    }
  }
  for (const auto& r : scorpion::server::RestApi::routes()) served.insert(r.method + " " + r.path);
  EXPECT_EQ(documented, served);
}
