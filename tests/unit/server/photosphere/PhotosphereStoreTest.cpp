// PhotosphereStore: folders named by the sweep's UTC time, the list newest first, ids checked.
#include "server/photosphere/PhotosphereStore.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using scorpion::server::photosphere::PhotosphereStore;
namespace fs = std::filesystem;

namespace {
struct TempDir {
  fs::path path = fs::temp_directory_path() /
                  ("store-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                   "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};
constexpr std::int64_t kUtc = 1'797'918'240'000'000;  // 2026-12-22 05:44:00 UTC
}  // namespace

TEST(PhotosphereStore, NamesFoldersByUtcTimeAndNeverReusesOne) {
  TempDir tmp;
  const PhotosphereStore store((tmp.path / "spheres").string());
  std::string error;
  const auto a = store.create(kUtc, error);
  const auto b = store.create(kUtc + 300'000, error);  // same second
  ASSERT_TRUE(a && b) << error;
  EXPECT_EQ(*a, "20261222-054400");
  EXPECT_EQ(*b, "20261222-054400-2");
  EXPECT_TRUE(fs::is_directory(store.folder(*a)));
}

TEST(PhotosphereStore, ListsOnlyFinishedPicturesNewestFirstWithTheirMeta) {
  TempDir tmp;
  const PhotosphereStore store(tmp.path.string());
  std::string error;
  const auto first = store.create(kUtc, error);
  const auto second = store.create(kUtc + 60'000'000, error);
  const auto unfinished = store.create(kUtc + 120'000'000, error);
  ASSERT_TRUE(first && second && unfinished);
  for (const auto& id : {*first, *second}) {
    std::ofstream(fs::path(store.folder(id)) / "pano.jpg") << "jpeg";
    ASSERT_TRUE(store.write_meta(id, {{"camera", "front"}, {"frames", 36}}, error)) << error;
  }
  const auto list = store.list();
  ASSERT_EQ(list.size(), 2U);
  EXPECT_EQ(list[0]["id"], *second);
  EXPECT_EQ(list[1]["id"], *first);
  EXPECT_EQ(list[0]["frames"], 36);
  EXPECT_EQ(list[0]["url"], "/api/v1/photospheres/" + *second + ".jpg");
  EXPECT_TRUE(store.pano_path(*first).has_value());
  EXPECT_FALSE(store.pano_path(*unfinished).has_value());
}

TEST(PhotosphereStore, RefusesIdsThatCouldLeaveTheFolder) {
  EXPECT_TRUE(PhotosphereStore::valid_id("20261222-054400-2"));
  EXPECT_FALSE(PhotosphereStore::valid_id(""));
  EXPECT_FALSE(PhotosphereStore::valid_id(".."));
  EXPECT_FALSE(PhotosphereStore::valid_id("a/b"));
  EXPECT_FALSE(PhotosphereStore::valid_id("x.jpg"));
  EXPECT_FALSE(PhotosphereStore::valid_id(std::string(65, 'a')));
  const PhotosphereStore store("/nonexistent");
  EXPECT_FALSE(store.pano_path("../etc").has_value());
}

TEST(PhotosphereStore, AFolderThatCannotBeMadeSaysWhatToSet) {
  const PhotosphereStore store("/proc/photospheres");
  std::string error;
  EXPECT_FALSE(store.create(kUtc, error).has_value());
  EXPECT_NE(error.find("photosphere.dir"), std::string::npos) << error;
}
