#include "server/photosphere/PhotosphereStore.hpp"

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>

namespace scorpion::server::photosphere {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
constexpr const char* kPano = "pano.jpg";
constexpr const char* kMeta = "photosphere.json";
}  // namespace

bool PhotosphereStore::valid_id(std::string_view id) {
  if (id.empty() || id.size() > 64) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '-';
  });
}

std::string PhotosphereStore::pano_url(std::string_view id) {
  return "/api/v1/photospheres/" + std::string(id) + ".jpg";
}

std::string PhotosphereStore::folder(std::string_view id) const {
  return (fs::path(dir_) / std::string(id)).string();
}

std::optional<std::string> PhotosphereStore::create(std::int64_t utc_us, std::string& error) const {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) {
    error = "cannot create the photosphere folder '" + dir_ + "': " + ec.message() +
            " (set photosphere.dir to a writable folder)";
    return std::nullopt;
  }
  const std::time_t t = static_cast<std::time_t>(utc_us / 1'000'000);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char base[32];
  std::strftime(base, sizeof base, "%Y%m%d-%H%M%S", &tm);
  for (int n = 1; n < 100; ++n) {
    const std::string id = n == 1 ? std::string(base) : std::string(base) + "-" + std::to_string(n);
    if (fs::create_directory(folder(id), ec)) return id;
    if (ec) {
      error = "cannot create a photosphere in '" + dir_ + "': " + ec.message() +
              " (set photosphere.dir to a writable folder)";
      return std::nullopt;
    }
  }
  error = "too many photospheres started in one second in '" + dir_ + "'";
  return std::nullopt;
}

bool PhotosphereStore::write_meta(const std::string& id, const json& meta,
                                  std::string& error) const {
  const fs::path final_path = fs::path(folder(id)) / kMeta;
  const fs::path tmp = fs::path(folder(id)) / (std::string(kMeta) + ".tmp");
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << meta.dump(2) << "\n";
    if (!out) {
      error = "cannot write " + tmp.string();
      return false;
    }
  }
  std::error_code ec;
  fs::rename(tmp, final_path, ec);
  if (ec) {
    error = "cannot write " + final_path.string() + ": " + ec.message();
    return false;
  }
  return true;
}

json PhotosphereStore::list() const {
  json out = json::array();
  std::error_code ec;
  if (!fs::is_directory(dir_, ec)) return out;
  std::vector<std::string> ids;
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    const std::string id = entry.path().filename().string();
    if (!valid_id(id) || !fs::exists(entry.path() / kPano, ec)) continue;
    ids.push_back(id);
  }
  // Ids are UTC times: newest first is reverse name order ("-2" sorts after its first).
  std::sort(ids.rbegin(), ids.rend());
  for (const auto& id : ids) {
    json meta = json::object();
    std::ifstream in(fs::path(folder(id)) / kMeta);
    if (in) {
      json j = json::parse(in, nullptr, false);
      if (j.is_object()) meta = std::move(j);
    }
    meta["id"] = id;
    meta["url"] = pano_url(id);
    out.push_back(std::move(meta));
  }
  return out;
}

std::optional<std::string> PhotosphereStore::pano_path(std::string_view id) const {
  if (!valid_id(id)) return std::nullopt;
  const fs::path p = fs::path(folder(id)) / kPano;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return std::nullopt;
  return p.string();
}

}  // namespace scorpion::server::photosphere
