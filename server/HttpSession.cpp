#include "server/HttpSession.hpp"

#include "proto/ServerMessages.hpp"
#include "server/RestApi.hpp"
#include "server/Server.hpp"

namespace scorpion::server {

namespace {
constexpr std::size_t kBodyLimit = 64 * 1024;
constexpr auto kIdleTimeout = std::chrono::seconds(60);
}  // namespace

HttpSession::HttpSession(tcp::socket&& socket, Server& server)
    : stream_(std::move(socket)), server_(server) {}

void HttpSession::run() {
  net::dispatch(stream_.get_executor(),
                beast::bind_front_handler(&HttpSession::do_read, shared_from_this()));
}

void HttpSession::shutdown() {
  net::post(stream_.get_executor(), [self = shared_from_this()] {
    error_code ec;
    self->stream_.socket().shutdown(tcp::socket::shutdown_both, ec);
    self->stream_.close();
  });
}

void HttpSession::do_read() {
  parser_.emplace();
  parser_->body_limit(kBodyLimit);
  stream_.expires_after(kIdleTimeout);
  http::async_read(stream_, buffer_, *parser_,
                   beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
}

void HttpSession::on_read(error_code ec, std::size_t) {
  if (ec == http::error::end_of_stream || ec == beast::error::timeout ||
      ec == net::error::operation_aborted || ec == net::error::connection_reset) {
    stream_.socket().shutdown(tcp::socket::shutdown_both, ec);
    return;
  }
  if (ec) {
    // A malformed or oversized request gets an answer naming the problem, then the close.
    // No request could be read, so answer as HTTP/1.1 to a request that never arrived.
    Request unread;
    unread.version(11);
    const bool too_large = ec == http::error::body_limit || ec == http::error::header_limit;
    auto res = json_response(
        unread, too_large ? http::status::payload_too_large : http::status::bad_request,
        proto::rest_error({too_large ? "too_large" : "bad_request",
                           too_large ? "the request is larger than 64 KiB"
                                     : "malformed HTTP request: " + ec.message(),
                           ""})
            .dump());
    res.keep_alive(false);
    send(std::move(res));
    return;
  }
  Request req = parser_->release();
  if (websocket::is_upgrade(req) || Server::is_stream_request(req)) {
    if (auto refused = server_.refuse(req)) {  // before the socket is handed over
      send(std::move(*refused));
      return;
    }
  }
  if (websocket::is_upgrade(req)) {
    std::string target(req.target());
    if (target.substr(0, target.find('?')) == "/ws") {
      if (auto full = server_.refuse_websocket(req)) {
        send(std::move(*full));
        return;
      }
      server_.start_websocket(stream_.release_socket(), std::move(req));
      return;
    }
    send(json_response(
        req, http::status::not_found,
        proto::rest_error({"not_found", "WebSocket is served at /ws only", ""}).dump()));
    return;
  }
  if (Server::is_stream_request(req)) {
    server_.start_stream(stream_.release_socket(), req);
    return;
  }
  server_.handle_http(req, [self = shared_from_this()](Response res) {
    net::post(self->stream_.get_executor(),
              [self, res = std::move(res)]() mutable { self->send(std::move(res)); });
  });
}

void HttpSession::send(Response res) {
  pending_ = std::make_shared<Response>(std::move(res));
  const bool keep = pending_->keep_alive();
  http::async_write(stream_, *pending_,
                    beast::bind_front_handler(&HttpSession::on_write, shared_from_this(), keep));
}

void HttpSession::on_write(bool keep_alive, error_code ec, std::size_t) {
  pending_.reset();
  if (ec) return;
  if (!keep_alive) {
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    return;
  }
  do_read();
}

}  // namespace scorpion::server
