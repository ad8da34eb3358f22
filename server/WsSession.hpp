#pragma once

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "proto/ClientMessages.hpp"
#include "server/Net.hpp"
#include "server/ServerConfig.hpp"
#include "server/TokenBucket.hpp"

namespace scorpion::server {

class WsHub;
class VehicleGateway;
namespace webrtc {
class WebRtcService;
}
namespace perception {
class PerceptionService;
}
namespace auth {
class AuthService;
enum class Role;
}  // namespace auth

// One WebSocket client (pilot or observer). Owns itself through shared_from_this; all its
// work runs on its strand. Writes are ordered: reliable messages (acks, alerts, state, errors)
// first and never dropped, then the newest-wins slots in turn (telemetry, and detections per
// camera): a newer message replaces the unsent one in its slot, so a slow client misses stale
// frames instead of building a queue. A client whose reliable backlog passes the limit is
// closed with 1008 rather than queued without bound.
class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  // 64 KiB (the kernel doubles it): an SDP offer or a burst of alerts fits, seconds of
  // telemetry do not, and it still moves 30 MB/s at a 2 ms tether RTT.
  static constexpr int kSendBufferBytes = 64 * 1024;
  // The largest client message taken (an SDP offer fits many times over).
  static constexpr std::size_t kMaxMessageBytes = 64 * 1024;

  WsSession(tcp::socket&& socket, WsHub& hub, VehicleGateway& gateway, const ServerConfig& cfg,
            std::uint64_t id, std::string peer, webrtc::WebRtcService* webrtc = nullptr,
            perception::PerceptionService* perception = nullptr);

  // The account that opened the socket (nothing: anonymous), checked per message (auth).
  void set_account(auth::AuthService* auth, std::optional<auth::Role> role, std::string name);
  void run(Request req);
  void send_reliable(std::shared_ptr<const std::string> msg);
  void send_telemetry(std::shared_ptr<const std::string> msg);
  // Detections of one camera: newest wins per camera, like telemetry.
  void send_detections(const std::string& camera, std::shared_ptr<const std::string> msg);
  // The arms' state: newest wins, like telemetry.
  void send_manipulators(std::shared_ptr<const std::string> msg) {
    send_latest("manipulators", std::move(msg));
  }
  // Server shutdown: closes the socket, which ends every pending operation (thread-safe).
  void shutdown();
  [[nodiscard]] std::uint64_t id() const { return id_; }
  [[nodiscard]] bool greeted() const { return greeted_; }

 private:
  void on_accept(error_code ec);
  void do_read();
  void on_read(error_code ec, std::size_t n);
  void handle_text(std::string_view text);
  void handle_hello(const proto::HelloMsg& m);
  void reply(const nlohmann::json& j);
  void reply_error(const proto::FieldError& e, std::int64_t id = 0);
  // An ack (ok) or an error for a command's answer from the control loop.
  void answer(bool ok, const char* command, const std::string& message, const std::string& code,
              std::int64_t id);
  void queue_reliable(std::shared_ptr<const std::string> msg);
  // Puts msg in its newest-wins slot (replacing an unsent one) and writes when idle.
  void send_latest(std::string slot, std::shared_ptr<const std::string> msg);
  void do_write();
  void on_write(error_code ec, std::size_t n);
  void finish();
  bool handle_webrtc(std::string_view text, std::int64_t id);
  // {"type": "manipulator", "arm", "axes"}: the pilot's arm velocities; only errors answer.
  // set_fault, clear_fault (the instructor, simulator only) and ack_alert (the pilot).
  bool handle_faults(std::string_view text, std::int64_t id);
  bool handle_manipulator(std::string_view text, std::int64_t id);
  // The answer to a command that a service completes later, from any thread: an ack naming
  // the command, or the error.
  std::function<void(const std::optional<proto::FieldError>&)> answer_later(const char* command,
                                                                            std::int64_t id);
  // start_photosphere / abort_photosphere: the pilot's sweep (server/photosphere).
  bool handle_photosphere(std::string_view text, std::int64_t id);
  // set_preprocess / set_yolo: the pilot's, checked and applied by PerceptionService as REST.
  void handle_perception(const proto::SetPerceptionMsg& m);
  // request_pilot, grant_pilot / deny_pilot: the hand-over (PilotHandover).
  void handle_request_pilot(std::int64_t id);
  void handle_answer_pilot(const proto::AnswerPilotMsg& m);
  void ping_tick();
  // False (the message dropped, and at most once a second a rate_limited error saying how
  // many) when the client sends faster than server.ws_rate_limit allows.
  bool within_rate();
  bool is_pilot() const;
  // False (and the error sent) when the account may not send this message type.
  bool allowed(std::string_view type, std::int64_t id);
  template <typename Cmd>
  void run_command(Cmd cmd, std::int64_t id, const char* name);

  websocket::stream<beast::tcp_stream> ws_;
  WsHub& hub_;
  VehicleGateway& gateway_;
  const ServerConfig& cfg_;
  std::uint64_t id_;
  std::string peer_;
  beast::flat_buffer buffer_;
  std::deque<std::shared_ptr<const std::string>> reliable_;
  std::size_t reliable_bytes_ = 0;
  // Newest-wins slots ("telemetry", "detections/<camera>"), written in turn after the slot
  // written last, so one busy slot never starves the others.
  std::map<std::string, std::shared_ptr<const std::string>> latest_;
  std::string last_slot_;
  bool writing_ = false;
  bool writing_reliable_ = false;
  bool closing_ = false;
  bool finished_ = false;
  bool greeted_ = false;
  proto::Role role_ = proto::Role::kObserver;
  std::string name_;
  webrtc::WebRtcService* webrtc_;
  perception::PerceptionService* perception_;
  auth::AuthService* auth_ = nullptr;
  std::optional<auth::Role> account_role_;
  std::string account_name_;
  net::steady_timer ping_timer_;
  bool pinging_ = false;
  TokenBucket rate_;
  std::uint64_t rate_dropped_ = 0;  // messages refused since the last rate_limited error
  std::int64_t rate_told_ns_ = 0;
  bool rate_told_ = false;
};

}  // namespace scorpion::server
