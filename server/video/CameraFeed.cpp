#include "server/video/CameraFeed.hpp"

#include "server/video/CameraJson.hpp"
#include "vehicle/sim/camera/SyntheticFeed.hpp"

namespace scorpion::server::video {

using nlohmann::json;

namespace {
constexpr std::size_t kClosedClientsKept = 32;
}

CameraFeed::CameraFeed(vehicle::media::capture::CameraConfig cfg,
                       vehicle::media::capture::CameraPipeline* pipeline, std::string build_error)
    : cfg_(std::move(cfg)), pipeline_(pipeline), build_error_(std::move(build_error)) {}

void CameraFeed::publish(const EncodedFrame& f) {
  std::vector<std::function<void()>> wake;
  {
    const std::lock_guard lock(mu_);
    auto& s = streams_[f.overlay ? 1 : 0];
    s.frame = f;
    ++s.n;
    wake.swap(s.waiters);
  }
  for (auto& w : wake) w();
}

bool CameraFeed::latest(bool overlay, EncodedFrame& out, std::uint64_t& n) const {
  const std::lock_guard lock(mu_);
  const auto& s = streams_[overlay ? 1 : 0];
  if (s.n == 0) return false;
  out = s.frame;
  n = s.n;
  return true;
}

void CameraFeed::when_newer(bool overlay, std::uint64_t after_n, std::function<void()> wake) {
  {
    const std::lock_guard lock(mu_);
    auto& s = streams_[overlay ? 1 : 0];
    if (s.n <= after_n) {
      s.waiters.push_back(std::move(wake));
      return;
    }
  }
  wake();
}

void CameraFeed::add_demand(bool overlay, int delta) {
  int d = 0;
  {
    const std::lock_guard lock(mu_);
    auto& s = streams_[overlay ? 1 : 0];
    s.demand = std::max(0, s.demand + delta);
    d = s.demand;
  }
  if (auto* b = mjpeg_[overlay ? 1 : 0]) b->set_demand(d);
}

std::shared_ptr<CameraFeed::Client> CameraFeed::add_client(std::string peer, bool overlay) {
  auto c = std::make_shared<Client>();
  c->peer = std::move(peer);
  c->overlay = overlay;
  const std::lock_guard lock(mu_);
  c->id = next_client_++;
  clients_.push_back(c);
  return c;
}

void CameraFeed::client_closed(const std::shared_ptr<Client>& c) {
  c->open = false;
  const std::lock_guard lock(mu_);
  std::size_t closed = 0;
  for (const auto& x : clients_) closed += x->open ? 0 : 1;
  // Keep the last closed clients visible in the statistics, not all of them forever.
  for (auto it = clients_.begin(); closed > kClosedClientsKept && it != clients_.end();) {
    if (!(*it)->open) {
      it = clients_.erase(it);
      --closed;
    } else {
      ++it;
    }
  }
}

std::string CameraFeed::status() const {
  if (!pipeline_) return "failed";
  const auto c = pipeline_->counters();
  if (!c.last_error.empty() && !c.playing) return "failed";
  if (c.stalled) return "stalled";
  return c.captured > 0 ? "playing" : "starting";
}

json CameraFeed::info_json(const CameraCalibration& calibration) const {
  json j = camera_config_json(cfg_);
  j["id"] = cfg_.id;
  const CameraCalibration::Published model = calibration.published(cfg_);
  j["intrinsics"] = intrinsics_json(model.intrinsics, model.source);
  if (!model.error.empty()) j["calibration_error"] = model.error;
  j["status"] = status();
  // The simulator builds its seabed for a few seconds after start (much longer under a
  // sanitizer): a script that needs the world in view waits for "ready".
  if (pipeline_ != nullptr) {
    if (const auto* feed = pipeline_->synthetic_feed(); feed != nullptr) {
      j["scene"] = feed->showing_world() ? "ready" : "preparing";
    }
  }
  std::string error = build_error_;
  if (pipeline_ && error.empty()) error = pipeline_->counters().last_error;
  j["error"] = error;
  j["h264_source"] = pipeline_ && pipeline_->h264_tee() != nullptr;
  j["streams"] = {{"mjpeg", "/video/" + cfg_.id + ".mjpg"},
                  {"mjpeg_overlay", "/video/" + cfg_.id + ".mjpg?overlay=1"},
                  {"snapshot", "/video/" + cfg_.id + "/snapshot.jpg"}};
  return j;
}

json CameraFeed::stats_json() const {
  json j = {{"camera", cfg_.id}, {"status", status()}};
  vehicle::media::capture::CameraPipeline::Counters c;
  if (pipeline_) c = pipeline_->counters();
  j["frames_captured"] = c.captured;
  j["frames_encoded"] = mjpeg_[0] != nullptr ? mjpeg_[0]->encoded() : 0;
  j["frames_encoded_overlay"] = mjpeg_[1] != nullptr ? mjpeg_[1]->encoded() : 0;
  j["restarts"] = c.restarts;
  j["stalled"] = c.stalled;
  json clients = json::array();
  int viewers = 0;
  const std::lock_guard lock(mu_);
  for (const auto& x : clients_) {
    viewers += x->open ? 1 : 0;
    clients.push_back({{"id", x->id},
                       {"peer", x->peer},
                       {"overlay", x->overlay},
                       {"open", x->open.load()},
                       {"frames_sent", x->sent.load()},
                       {"frames_skipped", x->skipped.load()},
                       {"bytes_sent", x->bytes.load()}});
  }
  j["viewers"] = viewers;
  j["encoder_demand"] = {{"mjpeg", streams_[0].demand}, {"mjpeg_overlay", streams_[1].demand}};
  j["clients"] = clients;
  return j;
}

}  // namespace scorpion::server::video
