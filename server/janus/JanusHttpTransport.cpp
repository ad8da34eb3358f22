#include "server/janus/JanusHttpTransport.hpp"

#include <memory>

namespace scorpion::server::janus {

JanusHttpTransport::JanusHttpTransport(HttpUrl base, std::chrono::milliseconds timeout)
    : base_(std::move(base)), timeout_(timeout) {}

JanusTransport::Result JanusHttpTransport::post(const std::string& path,
                                                const nlohmann::json& body) {
  Result out;
  tcp::resolver resolver(ioc_);
  beast::tcp_stream stream(ioc_);
  http::request<http::string_body> req{http::verb::post, base_.path + path, 11};
  req.set(http::field::host, base_.host + ":" + std::to_string(base_.port));
  req.set(http::field::content_type, "application/json");
  req.set(http::field::user_agent, "scorpiond");
  req.body() = body.dump();
  req.prepare_payload();
  beast::flat_buffer buffer;
  http::response<http::string_body> res;
  error_code failure;
  const char* stage = "resolve";
  // One deadline for the whole exchange: the stream's timer covers connect, write and read.
  stream.expires_after(timeout_);
  resolver.async_resolve(base_.host, std::to_string(base_.port),
                         [&](error_code ec, const tcp::resolver::results_type& results) {
                           if (ec) {
                             failure = ec;
                             return;
                           }
                           stage = "connect to";
                           stream.async_connect(results, [&](error_code ec2, const tcp::endpoint&) {
                             if (ec2) {
                               failure = ec2;
                               return;
                             }
                             stage = "send to";
                             http::async_write(stream, req, [&](error_code ec3, std::size_t) {
                               if (ec3) {
                                 failure = ec3;
                                 return;
                               }
                               stage = "read the reply of";
                               http::async_read(
                                   stream, buffer, res,
                                   [&](error_code ec4, std::size_t) { failure = ec4; });
                             });
                           });
                         });
  ioc_.restart();
  // The resolver has no timer of its own: the run is bounded too.
  ioc_.run_for(timeout_ + std::chrono::milliseconds(200));
  if (!ioc_.stopped()) {
    resolver.cancel();
    stream.cancel();
    ioc_.restart();
    ioc_.run_for(std::chrono::milliseconds(200));
    out.error = std::string("cannot ") + stage + " " + where() + ": no answer within " +
                std::to_string(timeout_.count()) + " ms";
    return out;
  }
  error_code ignored;
  stream.socket().shutdown(tcp::socket::shutdown_both, ignored);
  if (failure) {
    out.error = std::string("cannot ") + stage + " " + where() + ": " +
                (failure == beast::error::timeout
                     ? "no answer within " + std::to_string(timeout_.count()) + " ms"
                     : failure.message());
    return out;
  }
  if (res.result() != http::status::ok) {
    out.error = where() + path + " answered HTTP " + std::to_string(res.result_int()) +
                " (is this Janus's HTTP transport and its base path?)";
    return out;
  }
  out.ok = true;
  out.body = std::move(res.body());
  return out;
}

}  // namespace scorpion::server::janus
