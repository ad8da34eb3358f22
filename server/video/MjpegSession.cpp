#include "server/video/MjpegSession.hpp"

#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>

namespace scorpion::server::video {

MjpegSession::MjpegSession(tcp::socket&& socket, std::shared_ptr<CameraFeed> feed, bool overlay,
                           std::string peer, const vehicle::core::Clock& clock)
    : socket_(std::move(socket)),
      write_timer_(socket_.get_executor()),
      feed_(std::move(feed)),
      overlay_(overlay),
      clock_(clock) {
  client_ = feed_->add_client(std::move(peer), overlay_);
}

MjpegSession::~MjpegSession() {
  if (!closed_) {
    feed_->add_demand(overlay_, -1);
    feed_->client_closed(client_);
  }
}

void MjpegSession::run(const Request& req) {
  error_code ec;
  socket_.set_option(net::socket_base::send_buffer_size(kSendBufferBytes), ec);
  socket_.set_option(tcp::no_delay(true), ec);
  started_mono_ns_ = clock_.now_mono_ns();
  feed_->add_demand(overlay_, 1);
  const bool http10 = req.version() == 10;
  head_ = std::string(http10 ? "HTTP/1.0" : "HTTP/1.1") +
          " 200 OK\r\nServer: scorpiond\r\nContent-Type: multipart/x-mixed-replace; boundary=" +
          kBoundary +
          "\r\nCache-Control: no-store, no-cache, must-revalidate\r\nPragma: no-cache\r\n"
          "Connection: close\r\nX-Camera: " +
          feed_->id() + "\r\n\r\n";
  writing_ = true;
  arm_write_timer();
  net::async_write(
      socket_, net::buffer(head_),
      [self = shared_from_this()](error_code e, std::size_t n) { self->on_write(e, n); });
  do_read();
}

void MjpegSession::do_read() {
  // Nothing is expected from the viewer; a read that ends means it has gone.
  socket_.async_read_some(net::buffer(rx_),
                          [self = shared_from_this()](error_code ec, std::size_t) {
                            if (ec) {
                              self->close();
                              return;
                            }
                            self->do_read();
                          });
}

void MjpegSession::pump() {
  if (closed_ || writing_) return;
  CameraFeed::EncodedFrame f;
  std::uint64_t n = 0;
  const bool have = feed_->latest(overlay_, f, n);
  // A JPEG from before this viewer came (the encoder may have been idle since) is stale.
  const bool fresh = have && n > last_n_ && (last_n_ > 0 || f.t_encode_mono_ns >= started_mono_ns_);
  if (!fresh) {
    if (waiting_) return;
    waiting_ = true;
    std::weak_ptr<MjpegSession> weak = shared_from_this();
    feed_->when_newer(overlay_, have ? n : 0, [weak, ex = socket_.get_executor()] {
      net::post(ex, [weak] {
        if (auto self = weak.lock()) {
          self->waiting_ = false;
          self->pump();
        }
      });
    });
    return;
  }
  if (last_n_ > 0 && n > last_n_ + 1) client_->skipped += n - last_n_ - 1;
  last_n_ = n;
  jpeg_ = f.jpeg;
  head_ = std::string("--") + kBoundary +
          "\r\nContent-Type: image/jpeg\r\nContent-Length: " + std::to_string(jpeg_->size()) +
          "\r\nX-Frame-Seq: " + std::to_string(f.info.seq) +
          "\r\nX-Capture-Time-Us: " + std::to_string(f.info.t_capture_utc_us) +
          "\r\nX-Encode-Time-Us: " + std::to_string(f.t_encode_utc_us) +
          "\r\nX-Send-Time-Us: " + std::to_string(clock_.now_utc_us()) +
          "\r\nX-Rtp-Ts: " + std::to_string(f.info.rtp_ts()) + "\r\n\r\n";
  static const std::string kTail = "\r\n";
  const std::array<net::const_buffer, 3> bufs{net::buffer(head_), net::buffer(*jpeg_),
                                              net::buffer(kTail)};
  writing_ = true;
  arm_write_timer();
  net::async_write(socket_, bufs, [self = shared_from_this()](error_code e, std::size_t bytes) {
    if (!e && self->jpeg_) ++self->client_->sent;
    self->on_write(e, bytes);
  });
}

void MjpegSession::arm_write_timer() {
  write_timer_.expires_after(kWriteTimeout);
  write_timer_.async_wait([weak = std::weak_ptr<MjpegSession>(shared_from_this())](error_code ec) {
    auto self = weak.lock();
    if (!ec && self && self->writing_) self->close();
  });
}

void MjpegSession::on_write(error_code ec, std::size_t n) {
  writing_ = false;
  write_timer_.cancel();
  if (ec) {
    close();
    return;
  }
  client_->bytes += n;
  pump();
}

void MjpegSession::shutdown() {
  net::post(socket_.get_executor(), [self = shared_from_this()] { self->close(); });
}

void MjpegSession::close() {
  if (closed_) return;
  closed_ = true;
  write_timer_.cancel();
  feed_->add_demand(overlay_, -1);
  feed_->client_closed(client_);
  error_code ec;
  socket_.shutdown(tcp::socket::shutdown_both, ec);
  socket_.close(ec);
}

}  // namespace scorpion::server::video
