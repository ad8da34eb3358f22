#include "server/janus/HttpUrl.hpp"

#include <gtest/gtest.h>

using scorpion::server::janus::HttpUrl;

TEST(HttpUrl, TakesHostPortAndPathApart) {
  std::string why;
  const auto u = HttpUrl::parse("http://10.0.0.2:8088/janus/", why);
  ASSERT_TRUE(u) << why;
  EXPECT_EQ(u->host, "10.0.0.2");
  EXPECT_EQ(u->port, 8088);
  EXPECT_EQ(u->path, "/janus");
  EXPECT_EQ(u->text(), "http://10.0.0.2:8088/janus");
}

TEST(HttpUrl, DefaultsToPort80AndTheRoot) {
  std::string why;
  const auto u = HttpUrl::parse("http://topside", why);
  ASSERT_TRUE(u) << why;
  EXPECT_EQ(u->port, 80);
  EXPECT_EQ(u->path, "/");
}

TEST(HttpUrl, RefusesWhatItCannotReachAndSaysWhy) {
  std::string why;
  EXPECT_FALSE(HttpUrl::parse("https://topside/janus", why));
  EXPECT_NE(why.find("https"), std::string::npos);
  EXPECT_FALSE(HttpUrl::parse("topside:8088", why));
  EXPECT_NE(why.find("http://"), std::string::npos);
  EXPECT_FALSE(HttpUrl::parse("http://:8088/janus", why));
  EXPECT_NE(why.find("no host"), std::string::npos);
  EXPECT_FALSE(HttpUrl::parse("http://topside:99999/janus", why));
  EXPECT_NE(why.find("65535"), std::string::npos);
  EXPECT_FALSE(HttpUrl::parse("http://topside:80a/janus", why));
}
