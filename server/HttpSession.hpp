#pragma once

#include <memory>
#include <optional>

#include "server/Net.hpp"

namespace scorpion::server {

class Server;

// One HTTP connection: reads a request, answers it (static files, REST, or the WebSocket
// upgrade at /ws), then reads the next. One request at a time: a REST command's answer may
// take a control cycle, and the next request waits for it.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, Server& server);
  void run();
  // Server shutdown: closes the connection on its strand (thread-safe).
  void shutdown();

 private:
  void do_read();
  void on_read(error_code ec, std::size_t n);
  void send(Response res);
  void on_write(bool keep_alive, error_code ec, std::size_t n);

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  Server& server_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::shared_ptr<Response> pending_;
};

}  // namespace scorpion::server
