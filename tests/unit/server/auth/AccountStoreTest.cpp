#include "server/auth/AccountStore.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

using scorpion::server::auth::Account;
using scorpion::server::auth::AccountStore;
using scorpion::server::auth::Role;

namespace {
std::filesystem::path temp_dir(const char* name) {
  auto d = std::filesystem::temp_directory_path() /
           (std::string("scorpion-accounts-") + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}
}  // namespace

TEST(AccountStore, SavedOwnerOnlyAndReadAgain) {
  const auto dir = temp_dir("save");
  const auto path = (dir / "sub" / "accounts.json").string();
  AccountStore s(path);
  s.load();
  EXPECT_TRUE(s.empty()) << "no file: the first run";
  EXPECT_EQ(s.add({"alice", Role::kPilot, "$argon2id$x"}), "");
  EXPECT_EQ(s.add({"bob", Role::kObserver, "$argon2id$y"}), "");
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600U);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  AccountStore again(path);
  again.load();
  ASSERT_EQ(again.accounts().size(), 2U);
  EXPECT_EQ(again.find("alice")->role, Role::kPilot);
  EXPECT_EQ(again.find("bob")->password_hash, "$argon2id$y");
  EXPECT_EQ(again.remove("alice"), "");
  EXPECT_NE(again.remove("alice").find("no account"), std::string::npos);
  AccountStore third(path);
  third.load();
  EXPECT_EQ(third.accounts().size(), 1U);
  std::filesystem::remove_all(dir);
}

TEST(AccountStore, RefusalsNameTheField) {
  const auto dir = temp_dir("refuse");
  AccountStore s((dir / "a.json").string());
  EXPECT_EQ(s.add({"", Role::kPilot, "h"}).rfind("name:", 0), 0U);
  EXPECT_EQ(s.add({"a b", Role::kPilot, "h"}).rfind("name:", 0), 0U);
  EXPECT_EQ(s.add({std::string(65, 'a'), Role::kPilot, "h"}).rfind("name:", 0), 0U);
  EXPECT_EQ(s.add({"ok", Role::kPilot, ""}).rfind("password:", 0), 0U);
  EXPECT_EQ(s.add({"ok", Role::kPilot, "h"}), "");
  EXPECT_NE(s.add({"ok", Role::kAdmin, "h"}).find("exists"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(AccountStore, ABrokenFileIsAStartUpErrorNamingIt) {
  const auto dir = temp_dir("broken");
  const auto path = (dir / "a.json").string();
  for (const char* text :
       {"{", "[]", R"({"accounts": [{"name": "x"}]})",
        R"({"accounts": [{"name": "x", "role": "king", "password_hash": "h"}]})"}) {
    std::ofstream(path) << text;
    AccountStore s(path);
    try {
      s.load();
      ADD_FAILURE() << text << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}
