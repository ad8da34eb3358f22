#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "server/Net.hpp"

namespace scorpion::server::recording {

// One recording download (GET /api/v1/recordings/<name>), streamed from disk in 64 KiB chunks:
// the next chunk is read only once the previous one is written, so a slow client costs one
// chunk of memory, never the file. The size is taken when the request arrives, so a recording
// still being written sends what is on disk then. Serves a single Range (206, or 416 when it
// starts past the end). Reads run on the disk executor (a stalled disk never blocks the network
// thread); the rest on the socket's strand. Owns itself (shared_from_this); when the request
// was keep-alive the connection goes back to HTTP through resume.
class DownloadSession : public std::enable_shared_from_this<DownloadSession> {
 public:
  using Resume = std::function<void(tcp::socket)>;
  static constexpr std::size_t kChunkBytes = 64 * 1024;
  // A client that takes no bytes for this long is dropped (it holds a file descriptor).
  static constexpr std::chrono::seconds kWriteTimeout{30};

  DownloadSession(tcp::socket&& socket, net::any_io_executor disk, Resume resume);
  ~DownloadSession();

  // Server shutdown: closes the socket on its strand (thread-safe).
  void shutdown();
  // Answers req with a ready response (an error) instead of a file.
  void respond(Response res);
  // Sends the file at path (already checked to be a recording) as name.
  void send_file(const Request& req, const std::string& path, const std::string& name);

 private:
  using FileResponse = http::response<http::buffer_body>;
  void on_header(error_code ec, std::size_t n);
  void read_chunk();
  void on_chunk(ssize_t n, int err);
  void on_body(error_code ec, std::size_t n);
  void done(bool keep_alive);

  beast::tcp_stream stream_;
  net::any_io_executor disk_;
  Resume resume_;
  std::string name_;
  int fd_ = -1;
  std::uint64_t offset_ = 0;
  std::uint64_t remaining_ = 0;
  std::array<char, kChunkBytes> chunk_{};
  std::shared_ptr<Response> simple_;
  FileResponse res_;
  std::optional<http::response_serializer<http::buffer_body>> sr_;
};

}  // namespace scorpion::server::recording
