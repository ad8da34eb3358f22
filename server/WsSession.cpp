#include "server/WsSession.hpp"

#include <cstdio>
#include "proto/FaultMessages.hpp"

#include "proto/ProtocolVersion.hpp"
#include "proto/ServerMessages.hpp"
#include "server/PilotHandover.hpp"
#include "server/VehicleGateway.hpp"
#include "server/WsHub.hpp"
#include "server/auth/AuthService.hpp"
#include "server/faults/FaultService.hpp"
#include "server/manipulator/ManipulatorService.hpp"
#include "server/perception/PerceptionService.hpp"
#include "server/photosphere/PhotosphereService.hpp"
#include "server/webrtc/WebRtcService.hpp"

namespace scorpion::server {

using nlohmann::json;
using vehicle::control::ControlCommand;
using vehicle::control::ControlEvent;

namespace {

// 100, 12.5: a configured figure as a person wrote it.
std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

WsSession::WsSession(tcp::socket&& socket, WsHub& hub, VehicleGateway& gateway,
                     const ServerConfig& cfg, std::uint64_t id, std::string peer,
                     webrtc::WebRtcService* webrtc, perception::PerceptionService* perception)
    : ws_(std::move(socket)),
      hub_(hub),
      gateway_(gateway),
      cfg_(cfg),
      id_(id),
      peer_(std::move(peer)),
      webrtc_(webrtc),
      perception_(perception),
      ping_timer_(ws_.get_executor()),
      rate_(cfg.ws_rate_limit, cfg.ws_rate_burst) {}

bool WsSession::within_rate() {
  const std::int64_t now = gateway_.clock().now_mono_ns();
  if (rate_.take(now)) return true;
  ++rate_dropped_;
  if (!rate_told_ || now - rate_told_ns_ >= 1'000'000'000) {
    // One error a second at most: a flood is not answered by a flood (nor cut by the backlog).
    reply_error({"rate_limited",
                 std::to_string(rate_dropped_) +
                     " message(s) dropped: this client sends more "
                     "than " +
                     number_text(rate_.rate()) + " a second (burst " + number_text(rate_.burst()) +
                     ", server.ws_rate_limit); nothing was done for them",
                 ""});
    rate_dropped_ = 0;
    rate_told_ns_ = now;
    rate_told_ = true;
  }
  return false;
}

void WsSession::set_account(auth::AuthService* auth, std::optional<auth::Role> role,
                            std::string name) {
  auth_ = auth;
  account_role_ = role;
  account_name_ = std::move(name);
}

bool WsSession::allowed(std::string_view type, std::int64_t id) {
  if (auth_ == nullptr) return true;
  const auto d = auth_->check_ws(account_role_, type);
  if (!d.allowed) reply_error({d.code, d.message, "type"}, id);
  return d.allowed;
}

void WsSession::run(Request req) {
  beast::get_lowest_layer(ws_).expires_never();
  // A capped send buffer, as for MJPEG: whatever the kernel holds is a queue of stale
  // telemetry and detections for a slow client, out of reach of the newest-wins slots.
  error_code ec;
  beast::get_lowest_layer(ws_).socket().set_option(
      net::socket_base::send_buffer_size(kSendBufferBytes), ec);
  // Beast pings at half the idle timeout and drops a peer that stays silent for all of it, so a
  // closed tab, a pulled cable or a frozen browser frees its session within the timeout.
  websocket::stream_base::timeout t{};
  t.handshake_timeout = std::chrono::seconds(5);
  t.idle_timeout = std::chrono::milliseconds(static_cast<long>(cfg_.ws_idle_timeout_s * 1000));
  t.keep_alive_pings = true;
  ws_.set_option(t);
  // Beast's own limit closes with 1009 and no reason; ours (kMaxMessageBytes, in on_read)
  // answers an error naming the limit and the socket stays open. Beast's stops the absurd.
  ws_.read_message_max(16 * kMaxMessageBytes);
  ws_.set_option(websocket::stream_base::decorator(
      [](websocket::response_type& res) { res.set(http::field::server, "scorpiond"); }));
  ws_.async_accept(req, beast::bind_front_handler(&WsSession::on_accept, shared_from_this()));
}

void WsSession::on_accept(error_code ec) {
  if (ec) return;
  hub_.join(shared_from_this());
  do_read();
  ping_tick();
}

// A ping every third of the idle timeout (0.5 s of 1.5 s) besides Beast's own at half of it:
// the browser's pongs keep a live session open, and a session whose peer stopped answering
// (closed tab, pulled cable, SIGSTOPped browser) is cut by the idle timeout, which releases
// its WebRTC peers with it.
void WsSession::ping_tick() {
  if (closing_) return;
  if (!pinging_) {
    pinging_ = true;
    ws_.async_ping({}, [self = shared_from_this()](error_code) { self->pinging_ = false; });
  }
  ping_timer_.expires_after(
      std::chrono::milliseconds(static_cast<long>(cfg_.ws_idle_timeout_s * 1000 / 3)));
  ping_timer_.async_wait([self = shared_from_this()](error_code ec) {
    if (!ec) self->ping_tick();
  });
}

void WsSession::do_read() {
  ws_.async_read(buffer_, beast::bind_front_handler(&WsSession::on_read, shared_from_this()));
}

void WsSession::on_read(error_code ec, std::size_t) {
  if (ec) {
    finish();
    return;
  }
  if (!ws_.got_text()) {
    reply_error({"bad_type", "binary frames are not accepted; send JSON text frames", ""});
  } else if (buffer_.size() > kMaxMessageBytes) {
    reply_error({"too_large",
                 "the message has " + std::to_string(buffer_.size()) + " bytes; the limit is " +
                     std::to_string(kMaxMessageBytes) + " bytes (64 KiB): nothing was done",
                 ""});
  } else if (within_rate()) {
    const auto data = buffer_.cdata();
    handle_text(std::string_view(static_cast<const char*>(data.data()), data.size()));
  }
  buffer_.consume(buffer_.size());
  if (!closing_) do_read();
}

bool WsSession::is_pilot() const {
  return gateway_.lease().held_by_session(id_);
}

void WsSession::reply(const json& j) {
  queue_reliable(std::make_shared<const std::string>(j.dump()));
}

void WsSession::reply_error(const proto::FieldError& e, std::int64_t id) {
  reply(proto::ws_error(e, id));
}

void WsSession::handle_hello(const proto::HelloMsg& m) {
  const bool first = !greeted_;
  greeted_ = true;
  name_ = m.name.empty() ? "anonymous@" + peer_ : m.name;
  if (!account_name_.empty()) name_ = account_name_;  // a login names its sender, not the hello
  std::optional<proto::FieldError> refused;
  const auto seat =
      auth_ == nullptr ? auth::Decision{} : auth_->check_ws(account_role_, "hello_pilot");
  if (m.role == proto::Role::kPilot && !seat.allowed) {
    refused = proto::FieldError{seat.code, seat.message, "role"};
    role_ = proto::Role::kObserver;
  } else if (m.role == proto::Role::kPilot) {
    const bool had = is_pilot();
    refused = gateway_.lease().acquire_ws(id_, name_, gateway_.clock().now_mono_ns(),
                                          gateway_.clock().now_utc_us());
    role_ = refused ? proto::Role::kObserver : proto::Role::kPilot;
    if (!refused && !had) gateway_.pilot_changed();
  } else {
    if (gateway_.lease().release_ws(id_)) gateway_.pilot_lost();
    role_ = proto::Role::kObserver;
  }
  json w = {{"type", "welcome"},
            {"protocol", proto::kProtocolVersion},
            {"session", "s" + std::to_string(id_)},
            {"role", role_ == proto::Role::kPilot ? "pilot" : "observer"},
            {"name", name_},
            {"pilot", proto::pilot_json(gateway_.lease().info())},
            {"telemetry_hz", hub_.telemetry_hz()},
            {"input_timeout_s", gateway_.input_timeout_s()}};
  reply(w);
  if (refused) reply_error(*refused);
  if (first) reply(hub_.state_message());
  if (auto* h = hub_.handover()) reply(h->lease_message());
}

void WsSession::handle_request_pilot(std::int64_t id) {
  auto* h = hub_.handover();
  if (!allowed("request_pilot", id)) return;
  if (h == nullptr) {
    reply_error({"unavailable", "this server takes no requests to pilot", "type"}, id);
    return;
  }
  const auto asked = h->request(id_, {}, name_);
  if (asked.error) {
    reply_error(*asked.error, id);
    return;
  }
  if (asked.granted) role_ = proto::Role::kPilot;
  json ack = {{"type", "ack"},
              {"command", "request_pilot"},
              {"request_id", asked.request.id},
              {"message", asked.granted ? std::string("nobody held the lease: you are the pilot")
                                        : "request " + std::to_string(asked.request.id) +
                                              " sent: waiting for the pilot '" +
                                              gateway_.lease().info().name + "'"}};
  if (id != 0) ack["id"] = id;
  reply(ack);
}

void WsSession::handle_answer_pilot(const proto::AnswerPilotMsg& m) {
  const char* command = m.grant ? "grant_pilot" : "deny_pilot";
  if (!allowed(command, m.id)) return;
  auto* h = hub_.handover();
  if (h == nullptr) {
    reply_error({"unavailable", "this server takes no requests to pilot", "type"}, m.id);
    return;
  }
  if (!is_pilot()) {
    reply_error({"not_pilot", "only the pilot answers requests to pilot", "type"}, m.id);
    return;
  }
  if (auto e = h->answer(m.request_id, m.grant, name_)) {
    reply_error(*e, m.id);
    return;
  }
  if (m.grant) role_ = proto::Role::kObserver;
  json ack = {{"type", "ack"},
              {"command", command},
              {"request_id", m.request_id},
              {"message", m.grant ? "the seat is handed over: you are an observer now"
                                  : "request " + std::to_string(m.request_id) + " declined"}};
  if (m.id != 0) ack["id"] = m.id;
  reply(ack);
}

void WsSession::answer(bool ok, const char* command, const std::string& message,
                       const std::string& code, std::int64_t id) {
  if (ok) {
    json ack = {{"type", "ack"}, {"command", command}, {"message", message}};
    if (id != 0) ack["id"] = id;
    reply(ack);
  } else {
    reply_error({code, message, ""}, id);
  }
}

template <typename Cmd>
void WsSession::run_command(Cmd cmd, std::int64_t id, const char* name) {
  gateway_.command(cmd, [self = shared_from_this(), id, name](const ControlEvent& e) {
    net::post(self->ws_.get_executor(), [self, id, name, e] {
      if (e.ok) {
        json ack = {{"type", "ack"}, {"command", name}, {"message", std::string(e.message_str())}};
        if (id != 0) ack["id"] = id;
        self->reply(ack);
      } else {
        self->reply_error({std::string(e.code_str()), std::string(e.message_str()), ""}, id);
      }
    });
  });
}

// WebRTC signalling (webrtc_start/_sdp/_ice/_stop): parsed and answered by server/webrtc.
bool WsSession::handle_webrtc(std::string_view text, std::int64_t id) {
  if (webrtc_ == nullptr) return false;
  auto msg = webrtc::parse_message(text);
  if (!msg) return false;
  if (!greeted_) {
    reply_error({"missing_field", "send a hello before webrtc_start", "type"}, id);
    return true;
  }
  std::weak_ptr<WsSession> weak = shared_from_this();
  auto send = [weak](const json& j) {
    if (auto s = weak.lock()) s->send_reliable(std::make_shared<const std::string>(j.dump()));
  };
  if (auto err = webrtc_->handle(id_, *msg, send)) reply_error(*err, id);
  return true;
}

bool WsSession::handle_manipulator(std::string_view text, std::int64_t id) {
  auto* arms = hub_.manipulators();
  if (arms == nullptr || text.find("\"manipulator\"") == std::string_view::npos) return false;
  const json j = json::parse(text, nullptr, false);
  if (!j.is_object() || j.value("type", std::string()) != "manipulator") return false;
  if (j.contains("id") && j["id"].is_number_integer()) id = j["id"].get<std::int64_t>();
  if (!greeted_) {
    reply_error({"missing_field", "send a hello before manipulator commands", "type"}, id);
  } else if (!is_pilot()) {
    reply_error({"not_pilot", "only the pilot's console drives the manipulators", "type"}, id);
  } else if (!j.contains("arm") || !j["arm"].is_string()) {
    reply_error({"missing_field", "name the arm: {\"arm\": \"stinger\"}", "arm"}, id);
  } else if (!j.contains("axes")) {
    reply_error(
        {"missing_field", "send the axes' velocities: {\"axes\": {\"gripper\": -1}}", "axes"}, id);
  } else if (auto e = arms->command(j["arm"].get<std::string>(), j["axes"])) {
    reply_error(*e, id);
  }
  return true;
}

std::function<void(const std::optional<proto::FieldError>&)> WsSession::answer_later(
    const char* command, std::int64_t id) {
  return [self = shared_from_this(), id, command](const std::optional<proto::FieldError>& e) {
    net::post(self->ws_.get_executor(), [self, id, command, e] {
      if (e) {
        self->reply_error(*e, id);
      } else {
        self->answer(true, command, std::string(command) + " done", "", id);
      }
    });
  };
}

bool WsSession::handle_photosphere(std::string_view text, std::int64_t id) {
  auto* sphere = hub_.photosphere();
  if (sphere == nullptr || text.find("_photosphere\"") == std::string_view::npos) return false;
  json j = json::parse(text, nullptr, false);
  if (!j.is_object()) return false;
  const std::string type = j.value("type", std::string());
  if (type != "start_photosphere" && type != "abort_photosphere") return false;
  if (j.contains("id") && j["id"].is_number_integer()) id = j["id"].get<std::int64_t>();
  if (!greeted_) {
    reply_error({"missing_field", "send a hello before " + type, "type"}, id);
    return true;
  }
  if (!allowed(type, id)) return true;
  if (!is_pilot()) {
    reply_error({"not_pilot", "only the pilot's console starts and aborts a photosphere", "type"},
                id);
    return true;
  }
  const char* command = type == "start_photosphere" ? "start_photosphere" : "abort_photosphere";
  auto done = answer_later(command, id);
  if (type == "abort_photosphere") {
    sphere->abort(done);
    return true;
  }
  j.erase("type");
  j.erase("id");
  sphere->start(j, done);
  return true;
}

bool WsSession::handle_faults(std::string_view text, std::int64_t id) {
  auto parsed = proto::parse_fault_message(text, id);
  if (!parsed) return false;
  if (auto* err = std::get_if<proto::FieldError>(&*parsed)) {
    reply_error(*err, id);
    return true;
  }
  if (!greeted_) {
    reply_error({"missing_field", "send a hello first", "type"}, id);
    return true;
  }
  if (auto* ack = std::get_if<proto::AckAlertMsg>(&*parsed)) {
    if (!is_pilot()) {
      reply_error({"not_pilot", "only the pilot acknowledges alerts", "type"}, id);
    } else if (auto e = gateway_.acknowledge_alert(ack->alert_id, gateway_.lease().info().name)) {
      reply_error(*e, id);
    } else {
      answer(true, "ack_alert", "alert " + std::to_string(ack->alert_id) + " acknowledged", "", id);
    }
    return true;
  }
  const bool set = std::holds_alternative<proto::SetFaultMsg>(*parsed);
  const char* command = set ? "set_fault" : "clear_fault";
  if (!allowed(command, id)) return true;
  // A logged-in pilot or admin may inject from any console; anyone else only from the seat.
  if (!account_role_ && !is_pilot()) {
    reply_error(
        {"not_pilot", "only the pilot's console injects faults (or an admin's login)", "type"}, id);
    return true;
  }
  auto* faults = hub_.faults();
  if (faults == nullptr) {
    reply_error({"faults_unsupported", "this server has no fault injection", "type"}, id);
    return true;
  }
  auto done = answer_later(command, id);
  if (auto* m = std::get_if<proto::SetFaultMsg>(&*parsed)) {
    faults->set(m->fault, m->body, done);
  } else {
    faults->clear(std::get<proto::ClearFaultMsg>(*parsed).fault, done);
  }
  return true;
}

void WsSession::handle_text(std::string_view text) {
  std::int64_t id = 0;
  if (handle_webrtc(text, id)) return;
  if (handle_manipulator(text, id)) return;
  if (handle_faults(text, id)) return;
  if (handle_photosphere(text, id)) return;
  auto msg = proto::parse_client_message(text, &id);
  if (auto* err = std::get_if<proto::FieldError>(&msg)) {
    reply_error(*err, id);
    return;
  }
  if (auto* hello = std::get_if<proto::HelloMsg>(&msg)) {
    handle_hello(*hello);
    return;
  }
  if (!greeted_) {
    reply_error(
        {"missing_field",
         "send a hello first: {\"type\":\"hello\",\"protocol\":\"1.0\",\"role\":\"observer\"}",
         "type"},
        id);
    return;
  }
  if (auto* p = std::get_if<proto::SetPerceptionMsg>(&msg)) {
    handle_perception(*p);
    return;
  }
  if (auto* rp = std::get_if<proto::RequestPilotMsg>(&msg)) {
    handle_request_pilot(rp->id);
    return;
  }
  if (auto* ap = std::get_if<proto::AnswerPilotMsg>(&msg)) {
    handle_answer_pilot(*ap);
    return;
  }
  if (!is_pilot()) {
    const auto holder = gateway_.lease().info();
    reply_error(
        {"not_pilot",
         "this session is an observer and cannot command the vehicle" +
             (holder.held ? "; the pilot is '" + holder.name + "'"
                          : std::string("; send a hello with role 'pilot' to take the lease")),
         "type"},
        id);
    return;
  }
  if (auto* in = std::get_if<proto::InputMsg>(&msg)) {
    gateway_.input(in->input);
    return;
  }
  ControlCommand c;
  if (std::holds_alternative<proto::ArmMsg>(msg)) {
    c.kind = ControlCommand::Kind::kArm;
    run_command(c, id, "arm");
  } else if (std::holds_alternative<proto::DisarmMsg>(msg)) {
    c.kind = ControlCommand::Kind::kDisarm;
    run_command(c, id, "disarm");
  } else if (auto* m = std::get_if<proto::SetModeMsg>(&msg)) {
    c.kind = ControlCommand::Kind::kSetMode;
    c.mode = m->mode;
    run_command(c, id, "set_mode");
  } else if (auto* t = std::get_if<proto::SetThrusterMsg>(&msg)) {
    if (!allowed("set_thruster", id)) return;
    if (auto err = gateway_.thrusters().check_index(t->thruster, "thruster")) {
      reply_error(*err, id);
      return;
    }
    gateway_.set_thruster(t->thruster, t->enabled,
                          [self = shared_from_this(), id](const ControlEvent& e) {
                            net::post(self->ws_.get_executor(), [self, id, e] {
                              self->answer(e.ok, "set_thruster", std::string(e.message_str()),
                                           std::string(e.code_str()), id);
                            });
                          });
  } else if (auto* p = std::get_if<proto::SetParameterMsg>(&msg)) {
    if (!allowed("set_parameter", id)) return;
    const std::string name = p->name;
    gateway_.set_parameter(
        name, p->value, "value",
        [self = shared_from_this(), id, name](const std::optional<proto::FieldError>& err,
                                              const json& saved) {
          net::post(self->ws_.get_executor(), [self, id, name, err, saved] {
            if (err) {
              self->reply_error(*err, id);
              return;
            }
            const json value = self->gateway_.parameters().row(name)["value"];
            self->answer(true, "set_parameter",
                         name + " = " + value.dump() + "; " + saved["message"].get<std::string>(),
                         "", id);
          });
        });
  } else if (std::holds_alternative<proto::ReleasePilotMsg>(msg)) {
    role_ = proto::Role::kObserver;
    if (gateway_.lease().release_ws(id_)) gateway_.pilot_lost();
    json ack = {
        {"type", "ack"}, {"command", "release_pilot"}, {"message", "you are an observer now"}};
    if (id != 0) ack["id"] = id;
    reply(ack);
  }
}

void WsSession::handle_perception(const proto::SetPerceptionMsg& m) {
  const bool yolo = m.what == proto::SetPerceptionMsg::What::kYolo;
  const char* command = yolo ? "set_yolo" : "set_preprocess";
  if (!is_pilot()) {
    const auto holder = gateway_.lease().info();
    reply_error({"not_pilot",
                 std::string("this session is an observer: only the pilot changes what the "
                             "detectors run (") +
                     command + "), so two consoles never undo each other" +
                     (holder.held ? "; the pilot is '" + holder.name + "'"
                                  : std::string("; send a hello with role 'pilot' to take the "
                                                "lease")),
                 "type"},
                m.id);
    return;
  }
  if (perception_ == nullptr) {
    reply_error({"unavailable", "this server runs no perception; nothing to set", "type"}, m.id);
    return;
  }
  auto done = [self = shared_from_this(), id = m.id, command, camera = m.camera](
                  const std::optional<proto::FieldError>& err, const json& settings) {
    net::post(self->ws_.get_executor(), [self, id, command, camera, err, settings] {
      if (err) {
        // The settings' fields are inside `settings` here, at the top of the body over REST.
        proto::FieldError e = *err;
        if (e.field != "camera") e.field = e.field.empty() ? "settings" : "settings." + e.field;
        self->reply_error(e, id);
        return;
      }
      json ack = {{"type", "ack"},
                  {"command", command},
                  {"message", std::string(command) + " applied on camera '" + camera + "'"},
                  {"settings", settings}};
      if (id != 0) ack["id"] = id;
      self->reply(ack);
    });
  };
  if (yolo) {
    perception_->set_yolo(m.camera, m.settings, done);
  } else {
    perception_->set_preprocess(m.camera, m.settings, done);
  }
}

void WsSession::send_reliable(std::shared_ptr<const std::string> msg) {
  net::post(ws_.get_executor(), [self = shared_from_this(), msg = std::move(msg)]() mutable {
    self->queue_reliable(std::move(msg));
  });
}

void WsSession::send_telemetry(std::shared_ptr<const std::string> msg) {
  send_latest("telemetry", std::move(msg));
}

void WsSession::send_detections(const std::string& camera, std::shared_ptr<const std::string> msg) {
  send_latest("detections/" + camera, std::move(msg));
}

void WsSession::send_latest(std::string slot, std::shared_ptr<const std::string> msg) {
  net::post(ws_.get_executor(),
            [self = shared_from_this(), slot = std::move(slot), msg = std::move(msg)]() mutable {
              if (self->closing_ || !self->greeted_) return;
              self->latest_[slot] = std::move(msg);  // newest wins: an unsent older one is replaced
              self->do_write();
            });
}

void WsSession::queue_reliable(std::shared_ptr<const std::string> msg) {
  if (closing_) return;
  reliable_bytes_ += msg->size();
  reliable_.push_back(std::move(msg));
  if (reliable_.size() > cfg_.ws_backlog_messages || reliable_bytes_ > cfg_.ws_backlog_bytes) {
    // The client cannot keep up with messages that must not be dropped: cut it, say why.
    closing_ = true;
    reliable_.clear();
    latest_.clear();
    ws_.async_close(websocket::close_reason(websocket::close_code::policy_error,
                                            "reliable backlog limit passed; reconnect"),
                    [self = shared_from_this()](error_code) { self->finish(); });
    return;
  }
  do_write();
}

void WsSession::do_write() {
  if (writing_ || closing_) return;
  std::shared_ptr<const std::string> next;
  writing_reliable_ = !reliable_.empty();
  if (writing_reliable_) {
    next = reliable_.front();
  } else if (!latest_.empty()) {
    auto it = latest_.upper_bound(last_slot_);
    if (it == latest_.end()) it = latest_.begin();
    last_slot_ = it->first;
    next = std::move(it->second);
    latest_.erase(it);
  } else {
    return;
  }
  writing_ = true;
  ws_.text(true);
  ws_.async_write(net::buffer(*next), [self = shared_from_this(), next](
                                          error_code ec, std::size_t n) { self->on_write(ec, n); });
}

void WsSession::on_write(error_code ec, std::size_t) {
  writing_ = false;
  if (ec) {
    finish();
    return;
  }
  // The reliable front stays queued until its write completes, so it is never lost mid-way.
  if (writing_reliable_ && !reliable_.empty()) {
    reliable_bytes_ -= reliable_.front()->size();
    reliable_.pop_front();
  }
  do_write();
}

void WsSession::shutdown() {
  net::post(ws_.get_executor(), [self = shared_from_this()] {
    self->closing_ = true;
    self->reliable_.clear();
    self->latest_.clear();
    auto& tcp_stream = beast::get_lowest_layer(self->ws_);
    error_code ec;
    tcp_stream.socket().shutdown(tcp::socket::shutdown_both, ec);
    tcp_stream.close();
    self->finish();
  });
}

void WsSession::finish() {
  if (finished_) return;
  finished_ = true;
  closing_ = true;
  ping_timer_.cancel();
  if (webrtc_ != nullptr) webrtc_->session_closed(id_);
  hub_.leave(id_);
  if (auto* h = hub_.handover()) h->session_closed(id_);
  if (gateway_.lease().release_ws(id_)) gateway_.pilot_lost();
}

}  // namespace scorpion::server
