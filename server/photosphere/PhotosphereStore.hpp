#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace scorpion::server::photosphere {

// The photospheres kept in the data folder (`photosphere.dir`), one folder each, named by its
// id (the UTC time of the sweep, "20261222-054400", with "-2", "-3" for a second one in the
// same second): the sweep's frames (frame_00.jpg ...), the equirectangular picture (pano.jpg)
// and what the stitcher said (photosphere.json). Ids are checked before they become paths.
class PhotosphereStore {
 public:
  explicit PhotosphereStore(std::string dir) : dir_(std::move(dir)) {}

  // A new, empty folder for a sweep started at utc_us; nothing, with error naming the folder
  // and what to do, when it cannot be made.
  std::optional<std::string> create(std::int64_t utc_us, std::string& error) const;
  // Writes photosphere.json of that photosphere (atomically: a list never reads half of it).
  bool write_meta(const std::string& id, const nlohmann::json& meta, std::string& error) const;
  // Every photosphere with a picture, newest first: its photosphere.json plus id and url.
  [[nodiscard]] nlohmann::json list() const;
  // The picture's path when the id is well formed and the picture exists.
  [[nodiscard]] std::optional<std::string> pano_path(std::string_view id) const;

  [[nodiscard]] std::string folder(std::string_view id) const;
  [[nodiscard]] const std::string& dir() const { return dir_; }
  // Digits, letters and '-' only, 1-64 characters: never a path of its own.
  static bool valid_id(std::string_view id);
  static std::string pano_url(std::string_view id);

 private:
  std::string dir_;
};

}  // namespace scorpion::server::photosphere
