#include "server/StaticFiles.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace scorpion::server {

namespace fs = std::filesystem;

StaticFiles::StaticFiles(std::string root) : root_(fs::weakly_canonical(root).string()) {}

std::string StaticFiles::content_type(const std::string& path) {
  const auto ext = fs::path(path).extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
  if (ext == ".ico") return "image/x-icon";
  if (ext == ".woff2") return "font/woff2";
  return "application/octet-stream";
}

Response StaticFiles::serve(const Request& req) const {
  auto text = [&](http::status st, const std::string& body) {
    Response res{st, req.version()};
    res.set(http::field::server, "scorpiond");
    res.set(http::field::content_type, "text/plain; charset=utf-8");
    res.keep_alive(req.keep_alive());
    res.body() = body;
    res.prepare_payload();
    return res;
  };
  if (req.method() != http::verb::get && req.method() != http::verb::head) {
    auto res = text(http::status::method_not_allowed, "only GET and HEAD are allowed here\n");
    res.set(http::field::allow, "GET, HEAD");
    return res;
  }
  std::string target(req.target());
  if (const auto q = target.find('?'); q != std::string::npos) target.resize(q);
  if (target.empty() || target[0] != '/' || target.find("..") != std::string::npos ||
      target.find('\0') != std::string::npos) {
    return text(http::status::bad_request, "bad path\n");
  }
  fs::path p = fs::path(root_) / target.substr(1);
  std::error_code ec;
  if (fs::is_directory(p, ec)) p /= "index.html";
  const auto canon = fs::weakly_canonical(p, ec);
  const std::string c = canon.string();
  if (ec || c.compare(0, root_.size(), root_) != 0 || !fs::is_regular_file(canon, ec)) {
    return text(http::status::not_found, "not found: " + target + "\n");
  }
  std::ifstream in(canon, std::ios::binary);
  std::ostringstream body;
  body << in.rdbuf();
  Response res{http::status::ok, req.version()};
  res.set(http::field::server, "scorpiond");
  res.set(http::field::content_type, content_type(c));
  res.set(http::field::cache_control, "no-cache");
  res.keep_alive(req.keep_alive());
  if (req.method() != http::verb::head) res.body() = body.str();
  res.prepare_payload();
  if (req.method() == http::verb::head) res.content_length(body.str().size());
  return res;
}

}  // namespace scorpion::server
