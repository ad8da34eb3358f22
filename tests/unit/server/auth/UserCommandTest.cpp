#include "server/tools/UserCommand.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "server/auth/AccountStore.hpp"
#include "server/auth/PasswordHasher.hpp"

using scorpion::server::tools::user_command;

namespace {
struct Run {
  int code;
  std::string out, err;
};
Run run(const std::vector<std::string>& args, const std::string& stdin_text = "") {
  std::istringstream in(stdin_text);
  std::ostringstream out, err;
  const int code = user_command(args, in, out, err);
  return {code, out.str(), err.str()};
}
}  // namespace

TEST(UserCommand, AddListRemoveThroughTheConfigsAccountsFile) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("scorpion-user-cmd-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto accounts = (dir / "accounts.json").string();
  const auto config = (dir / "scorpiond.json").string();
  std::ofstream(config) << R"({"auth": {"accounts_file": ")" << accounts << R"("}})";

  auto r = run({"user", "add", "alice", "--role", "pilot", "--password-stdin", "--config", config},
               "s3cret-pw\n");
  ASSERT_EQ(r.code, 0) << r.err;
  scorpion::server::auth::AccountStore store(accounts);
  store.load();
  ASSERT_TRUE(store.find("alice"));
  EXPECT_TRUE(scorpion::server::auth::PasswordHasher::verify(store.find("alice")->password_hash,
                                                             "s3cret-pw"));
  EXPECT_EQ(run({"user", "add", "alice", "--role", "admin", "--password-stdin", "--config", config},
                "another-pw\n")
                .code,
            1);
  r = run({"user", "add", "bob", "--role", "king", "--password-stdin", "--config", config}, "x\n");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("pilot|manipulator|observer|admin|script"), std::string::npos) << r.err;
  r = run({"user", "add", "bob", "--role", "observer", "--config", config}, "long-enough\n");
  EXPECT_NE(r.err.find("--password-stdin"), std::string::npos) << r.err;
  r = run({"user", "add", "bob", "--role", "observer", "--password-stdin", "--config", config},
          "short\n");
  EXPECT_NE(r.err.find("8 characters"), std::string::npos) << r.err;

  r = run({"user", "list", "--config", config});
  EXPECT_EQ(r.out, "alice\tpilot\n");
  EXPECT_EQ(run({"user", "remove", "alice", "--config", config}).code, 0);
  EXPECT_EQ(run({"user", "remove", "alice", "--config", config}).code, 1);
  EXPECT_EQ(run({"user", "list", "--config", config}).out, "");
  std::filesystem::remove_all(dir);
}
