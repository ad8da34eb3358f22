#include "server/WsHub.hpp"

#include "proto/ServerMessages.hpp"
#include "server/PilotHandover.hpp"
#include "server/WsSession.hpp"
#include "server/manipulator/ManipulatorService.hpp"

namespace scorpion::server {

using vehicle::control::ControlEvent;

WsHub::WsHub(net::io_context& ioc, VehicleGateway& gateway, double telemetry_hz)
    : gateway_(gateway), timer_(ioc), hz_(telemetry_hz), ioc_(ioc) {
  gateway_.on_event([this](const ControlEvent& e, std::uint64_t /*seq*/) {
    broadcast(proto::state_message(e.armed, e.mode, e.input_stale, gateway_.lease().info(),
                                   e.t_mono_ns, e.t_utc_us));
  });
  gateway_.on_alert([this](const nlohmann::json& msg) { broadcast(msg); });
  gateway_.on_pilot([this] {
    broadcast_state();
    if (handover_ != nullptr) handover_->broadcast();
  });
}

void WsHub::start() {
  next_ = std::chrono::steady_clock::now();
  tick();
}

void WsHub::stop() {
  stopped_ = true;
  timer_.cancel();
}

void WsHub::close_all() {
  for (auto& [id, weak] : sessions_) {
    if (auto s = weak.lock()) s->shutdown();
  }
}

void WsHub::join(const std::shared_ptr<WsSession>& s) {
  sessions_[s->id()] = s;
}

void WsHub::leave(std::uint64_t id) {
  sessions_.erase(id);
}

void WsHub::deliver(std::function<void()> send) {
  if (delay_.count() <= 0) {
    send();
    return;
  }
  auto t = std::make_shared<net::steady_timer>(ioc_, delay_);
  t->async_wait([this, t, send = std::move(send)](error_code ec) {
    if (!ec && !stopped_) send();
  });
}

void WsHub::set_tether_down(bool down, const std::string& reason) {
  tether_down_ = down;
  tether_reason_ = reason;
  if (down) close_all();
}

void WsHub::broadcast(const nlohmann::json& msg) {
  // Serialised once, shared by every session.
  const auto text = std::make_shared<const std::string>(msg.dump());
  deliver([this, text] {
    for (auto& [id, weak] : sessions_) {
      if (auto s = weak.lock(); s && s->greeted()) s->send_reliable(text);
    }
  });
}

void WsHub::send_to(std::uint64_t id, const nlohmann::json& msg) {
  const auto it = sessions_.find(id);
  if (it == sessions_.end()) return;
  if (auto s = it->second.lock()) s->send_reliable(std::make_shared<const std::string>(msg.dump()));
}

void WsHub::broadcast_detections(const std::string& camera, const nlohmann::json& msg) {
  const auto text = std::make_shared<const std::string>(msg.dump());
  deliver([this, camera, text] {
    for (auto& [id, weak] : sessions_) {
      if (auto s = weak.lock(); s && s->greeted()) s->send_detections(camera, text);
    }
  });
}

nlohmann::json WsHub::state_message() const {
  vehicle::control::ControlSnapshot snap;
  gateway_.snapshot(snap);
  const auto& clock = gateway_.clock();
  return proto::state_message(snap.armed, snap.mode, snap.input_stale, gateway_.lease().info(),
                              clock.now_mono_ns(), clock.now_utc_us());
}

void WsHub::broadcast_state() {
  broadcast(state_message());
}

void WsHub::tick() {
  if (stopped_) return;
  vehicle::control::ControlSnapshot snap;
  if (!sessions_.empty() && gateway_.snapshot(snap) && snap.cycle != last_cycle_) {
    last_cycle_ = snap.cycle;
    nlohmann::json j = proto::telemetry_json(snap, ++telemetry_seq_, gateway_.lease().info());
    j["type"] = "telemetry";
    const auto text = std::make_shared<const std::string>(j.dump());
    deliver([this, text] {
      for (auto& [id, weak] : sessions_) {
        if (auto s = weak.lock()) s->send_telemetry(text);
      }
    });
    if (manipulators_ != nullptr && !manipulators_->empty() && telemetry_seq_ % 2 == 0) {
      nlohmann::json m = manipulators_->state_json();
      m["type"] = "manipulators";
      const auto arms = std::make_shared<const std::string>(m.dump());
      for (auto& [id, weak] : sessions_) {
        if (auto s = weak.lock()) s->send_manipulators(arms);
      }
    }
  }
  // Fixed-rate schedule: the next tick is due one period after the last one was due.
  next_ += std::chrono::nanoseconds(static_cast<long long>(1e9 / hz_));
  const auto now = std::chrono::steady_clock::now();
  if (next_ < now) next_ = now;
  timer_.expires_at(next_);
  timer_.async_wait([this](error_code ec) {
    if (!ec) tick();
  });
}

}  // namespace scorpion::server
