#include "server/janus/JanusMountpoints.hpp"

#include <cmath>

#include "server/janus/JanusApi.hpp"

namespace scorpion::server::janus {

namespace {
constexpr std::int64_t kFirstRetryNs = 500'000'000;
}

JanusMountpoints::JanusMountpoints(JanusTransport& transport, const JanusConfig& cfg,
                                   OnViewerJoined on_join, std::int64_t poll_ns)
    : transport_(transport),
      cfg_(cfg),
      on_join_(std::move(on_join)),
      poll_ns_(poll_ns),
      backoff_(kFirstRetryNs, static_cast<std::int64_t>(std::llround(cfg.retry_max_s * 1e9))) {
  for (const auto& c : cfg_.cameras) {
    Mount m;
    m.camera = c.id;
    m.port = c.port;
    m.rtcp_port = c.rtcp_port;
    m.mountpoint = c.mountpoint;
    status_.mounts.push_back(m);
  }
}

std::string JanusMountpoints::next_transaction() {
  return "scorpion-" + std::to_string(++transactions_);
}

JanusTransport::Result JanusMountpoints::post(const std::string& path, const nlohmann::json& body) {
  return transport_.post(path, body);
}

void JanusMountpoints::go_down(const std::string& why) {
  session_ = 0;
  handle_ = 0;
  const auto delay = backoff_.failed(now_ns_);
  std::lock_guard lock(mutex_);
  status_.state = "down";
  char secs[32];
  std::snprintf(secs, sizeof secs, "%.1f", static_cast<double>(delay) / 1e9);
  status_.error = why + "; trying again in " + secs +
                  " s (is the topside Janus running? "
                  "package-scripts/janus/janus-topside.sh, docs/scale-out.md)";
  for (auto& m : status_.mounts) {
    m.created = false;
    m.viewers = 0;
  }
}

void JanusMountpoints::step(std::int64_t now_ns) {
  now_ns_ = now_ns;
  if (session_ == 0) {
    if (!backoff_.due(now_ns)) return;
    if (!connect()) return;
    backoff_.succeeded();
    next_poll_ns_ = now_ns;
  }
  if (now_ns < next_poll_ns_) return;
  next_poll_ns_ = now_ns + poll_ns_;
  poll();
}

bool JanusMountpoints::connect() {
  auto r = post("", JanusApi::create_session(next_transaction()));
  if (!r.ok) {
    go_down(r.error);
    return false;
  }
  auto reply = JanusApi::parse(r.body);
  if (!reply.ok || reply.id == 0) {
    go_down("Janus at " + transport_.where() + " refused a session: " + reply.error);
    return false;
  }
  session_ = reply.id;
  r = post("/" + std::to_string(session_), JanusApi::attach_streaming(next_transaction()));
  reply = r.ok ? JanusApi::parse(r.body) : JanusApi::Reply{};
  if (!r.ok || !reply.ok || reply.id == 0) {
    go_down(!r.ok ? r.error
                  : "Janus at " + transport_.where() +
                        " has no streaming plugin (janus.plugin.streaming): " + reply.error);
    return false;
  }
  handle_ = reply.id;
  std::vector<Mount> mounts;
  {
    std::lock_guard lock(mutex_);
    mounts = status_.mounts;
  }
  for (auto& m : mounts) {
    if (!create_mount(m) && session_ == 0) return false;
  }
  std::lock_guard lock(mutex_);
  status_.mounts = mounts;
  status_.state = "up";
  status_.error.clear();
  return true;
}

bool JanusMountpoints::create_mount(Mount& m) {
  const std::string path = "/" + std::to_string(session_) + "/" + std::to_string(handle_);
  JanusConfig::Camera cam{m.camera, m.port, m.mountpoint, m.rtcp_port};
  for (int attempt = 0; attempt < 2; ++attempt) {
    const auto r = post(path, JanusApi::create_mountpoint(next_transaction(), cam, cfg_.admin_key));
    if (!r.ok) {
      go_down(r.error);
      return false;
    }
    const auto reply = JanusApi::parse(r.body);
    if (reply.ok) {
      m.created = true;
      m.error.clear();
      return true;
    }
    if (reply.error_code != JanusApi::kMountpointExists || attempt > 0) {
      m.created = false;
      m.error = "Janus refused mountpoint " + std::to_string(m.mountpoint) + " on port " +
                std::to_string(m.port) + ": " + reply.error + " (check janus.cameras." + m.camera +
                " and janus.admin_key)";
      return false;
    }
    // Left by an earlier run (a crash, a kill): its settings may differ, so it is replaced.
    (void)post(path,
               JanusApi::destroy_mountpoint(next_transaction(), m.mountpoint, cfg_.admin_key));
  }
  return false;
}

void JanusMountpoints::poll() {
  const std::string path = "/" + std::to_string(session_) + "/" + std::to_string(handle_);
  std::vector<Mount> mounts;
  {
    std::lock_guard lock(mutex_);
    mounts = status_.mounts;
  }
  std::vector<std::string> joined;
  for (auto& m : mounts) {
    if (!m.created && !create_mount(m)) {
      if (session_ == 0) return;
      continue;
    }
    const auto r = post(path, JanusApi::mountpoint_info(next_transaction(), m.mountpoint));
    if (!r.ok) {
      go_down(r.error);
      return;
    }
    const auto reply = JanusApi::parse(r.body);
    if (!reply.ok) {
      if (reply.error_code == JanusApi::kNoSuchMountpoint) {
        m.created = false;  // destroyed behind our back: made again on the next poll
        m.error = "mountpoint " + std::to_string(m.mountpoint) + " disappeared; creating it again";
        continue;
      }
      go_down("Janus at " + transport_.where() + ": " + reply.error);  // e.g. its session expired
      return;
    }
    const int viewers = JanusApi::viewers(reply.plugin);
    if (viewers > m.viewers) {
      ++m.viewer_joins;
      joined.push_back(m.camera);
    }
    m.viewers = viewers;
    m.media_age_ms = JanusApi::media_age_ms(reply.plugin);
  }
  {
    std::lock_guard lock(mutex_);
    status_.mounts = mounts;
  }
  for (const auto& cam : joined) {
    if (on_join_) on_join_(cam);
  }
}

void JanusMountpoints::shutdown() {
  if (session_ == 0) return;
  const std::string path = "/" + std::to_string(session_) + "/" + std::to_string(handle_);
  std::lock_guard lock(mutex_);
  for (auto& m : status_.mounts) {
    if (!m.created) continue;
    (void)transport_.post(
        path, JanusApi::destroy_mountpoint(next_transaction(), m.mountpoint, cfg_.admin_key));
    m.created = false;
  }
  (void)transport_.post("/" + std::to_string(session_),
                        JanusApi::destroy_session(next_transaction()));
  session_ = 0;
  status_.state = "down";
  status_.error = "scorpiond is shutting down";
}

JanusMountpoints::Status JanusMountpoints::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

}  // namespace scorpion::server::janus
