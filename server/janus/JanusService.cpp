#include "server/janus/JanusService.hpp"

#include <chrono>
#include <cmath>
#include <iostream>

#include "server/janus/HttpUrl.hpp"
#include "server/janus/JanusHttpTransport.hpp"

namespace scorpion::server::janus {

using nlohmann::json;

JanusService::JanusService(vehicle::media::CameraSet& cameras, const vehicle::core::Clock& clock,
                           JanusConfig cfg)
    : cameras_(cameras), clock_(clock), cfg_(std::move(cfg)) {}

JanusService::~JanusService() {
  stop();
}

void JanusService::start() {
  if (!cfg_.configured() || thread_.joinable()) return;
  std::string why;
  const auto url = HttpUrl::parse(cfg_.url, why);
  if (!url) {  // the config check refuses this already; kept for a config built in code
    std::cerr << "scorpiond: janus.url '" << cfg_.url << "' " << why << std::endl;
    return;
  }
  rtp_host_ = cfg_.rtp_host.empty() ? url->host : cfg_.rtp_host;
  for (const auto& c : cfg_.cameras) {
    auto* stream = cameras_.find(c.id);
    if (stream == nullptr) {
      push_errors_[c.id] =
          "no camera '" + c.id + "' (janus.cameras." + c.id + "); cameras: " + cameras_.ids_text();
      std::cerr << "scorpiond: " << push_errors_[c.id] << std::endl;
      continue;
    }
    try {
      pushes_[c.id] = &stream->start_rtp_push({rtp_host_, c.port, c.rtcp_port});
    } catch (const std::exception& e) {
      push_errors_[c.id] = e.what();
      std::cerr << "scorpiond: janus: " << e.what() << std::endl;
    }
  }
  transport_ = std::make_unique<JanusHttpTransport>(
      *url, std::chrono::milliseconds(std::lround(cfg_.request_timeout_s * 1000)));
  mounts_ = std::make_unique<JanusMountpoints>(*transport_, cfg_, [this](const std::string& cam) {
    // A new viewer starts at the next keyframe: ask for one now (the encoder's limiter keeps a
    // crowd joining from turning the stream into keyframes).
    const auto it = pushes_.find(cam);
    if (it != pushes_.end()) it->second->request_keyframe();
  });
  stopping_ = false;
  thread_ = std::thread([this] { run(); });
  std::cout << "scorpiond: pushing " << pushes_.size() << " camera(s) as RTP to " << rtp_host_
            << " for the topside Janus at " << cfg_.url << std::endl;
}

void JanusService::run() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    mounts_->step(clock_.now_mono_ns());
    lock.lock();
    wake_.wait_for(lock, std::chrono::milliseconds(100), [this] { return stopping_; });
  }
  lock.unlock();
  mounts_->shutdown();
}

void JanusService::stop() {
  if (thread_.joinable()) {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  for (const auto& [id, push] : pushes_) {
    if (auto* stream = cameras_.find(id)) stream->stop_rtp_push();
  }
  pushes_.clear();
}

json JanusService::status_json() const {
  if (!cfg_.configured()) return {{"configured", false}};
  const auto st = mounts_ ? mounts_->status() : JanusMountpoints::Status{};
  json cams = json::array();
  for (const auto& c : cfg_.cameras) {
    json cam = {{"camera", c.id},     {"mountpoint_id", c.mountpoint},
                {"port", c.port},     {"created", false},
                {"viewers", 0},       {"viewer_joins", 0},
                {"rtp_packets", 0},   {"rtp_bytes", 0},
                {"receiving", false}, {"error", ""}};
    for (const auto& m : st.mounts) {
      if (m.camera != c.id) continue;
      cam["created"] = m.created;
      cam["viewers"] = m.viewers;
      cam["viewer_joins"] = m.viewer_joins;
      // Janus says how long ago its last packet arrived: the RTP reaches it (firewall, host).
      cam["receiving"] = m.created && m.media_age_ms >= 0 && m.media_age_ms < 2000;
      cam["error"] = m.error;
    }
    cam["rtcp_port"] = c.rtcp_port;
    json rtcp = {{"reports_sent", 0},      {"pli", 0},       {"fir", 0},
                 {"keyframe_requests", 0}, {"malformed", 0}, {"error", ""}};
    if (const auto it = pushes_.find(c.id); it != pushes_.end()) {
      cam["rtp_packets"] = it->second->packets();
      cam["rtp_bytes"] = it->second->bytes();
      if (const auto* link = it->second->rtcp()) {
        const auto k = link->counters();
        rtcp = {{"reports_sent", k.reports_sent},
                {"pli", k.pli},
                {"fir", k.fir},
                {"keyframe_requests", k.keyframe_requests},
                {"malformed", k.malformed},
                {"error", k.error}};
      }
    }
    cam["rtcp"] = rtcp;
    if (const auto it = push_errors_.find(c.id); it != push_errors_.end())
      cam["error"] = it->second;
    cams.push_back(cam);
  }
  return {{"configured", true},
          {"url", cfg_.url},
          {"public_url", cfg_.public_url.empty() ? cfg_.url : cfg_.public_url},
          {"rtp_host", rtp_host_},
          {"state", st.state},
          {"error", st.error},
          {"cameras", cams}};
}

}  // namespace scorpion::server::janus
