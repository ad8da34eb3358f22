#pragma once

#include <string>

#include "server/Net.hpp"

namespace scorpion::server {

// Serves the browser console from one folder. Paths are confined to it (no "..", no
// symlinks out); a folder answers with its index.html.
class StaticFiles {
 public:
  explicit StaticFiles(std::string root);

  [[nodiscard]] Response serve(const Request& req) const;
  [[nodiscard]] const std::string& root() const { return root_; }
  static std::string content_type(const std::string& path);

 private:
  std::string root_;
};

}  // namespace scorpion::server
