#include "server/alerts/AlertBook.hpp"

#include "proto/ServerMessages.hpp"

namespace scorpion::server::alerts {

using nlohmann::json;
using vehicle::control::ControlEvent;
using vehicle::safety::AlertSeverity;

json AlertBook::record(const ControlEvent& e, std::int64_t now_ns) {
  const std::uint64_t id = next_id_++;
  json msg = proto::alert_json(id, e);
  const std::string code(e.code_str());
  const bool critical = e.severity == AlertSeverity::kCritical;
  if (!e.condition) {
    // An event (a pilot lost, a camera restarted): told once, kept in the history only.
    msg["requires_ack"] = false;
  } else if (e.alert_active) {
    Active& a = active_[code];
    const bool was_acked = a.acknowledged && a.message.value("severity", "") == msg["severity"];
    a.message = msg;
    // A critical alert waits for the pilot; re-graded to the same severity it keeps its
    // acknowledgement, escalated it needs a new one.
    a.needs_ack = critical;
    a.acknowledged = was_acked;
    if (!was_acked) a.acknowledged_by.clear();
    a.repeats = 0;
    a.next_repeat_ns = now_ns + repeat_ns_;
    msg["requires_ack"] = a.needs_ack && !a.acknowledged;
  } else {
    active_.erase(code);
    msg["requires_ack"] = false;
  }
  history_.push_back(msg);
  if (history_.size() > kHistory) history_.pop_front();
  return msg;
}

std::optional<proto::FieldError> AlertBook::acknowledge(std::uint64_t id, const std::string& by,
                                                        std::int64_t now_ns,
                                                        std::int64_t now_utc_us, json& message) {
  (void)now_ns;
  for (auto& [code, a] : active_) {
    if (a.message.value("id", std::uint64_t{0}) != id) continue;
    if (!a.needs_ack) {
      return proto::FieldError{"not_needed",
                               "alert " + std::to_string(id) + " ('" + code +
                                   "') is not critical and needs no acknowledgement",
                               "alert_id"};
    }
    a.acknowledged = true;
    a.acknowledged_by = by;
    message = {{"type", "alert_ack"},
               {"alert_id", id},
               {"code", code},
               {"by", by},
               {"t_utc_us", now_utc_us}};
    return std::nullopt;
  }
  return proto::FieldError{"unknown_alert",
                           "no alert in force has id " + std::to_string(id) +
                               " (it cleared, or was re-raised under a new id); GET "
                               "/api/v1/alerts lists the active ones",
                           "alert_id"};
}

std::vector<json> AlertBook::due_repeats(std::int64_t now_ns) {
  std::vector<json> out;
  for (auto& [code, a] : active_) {
    if (!a.needs_ack || a.acknowledged || now_ns < a.next_repeat_ns) continue;
    ++a.repeats;
    a.next_repeat_ns = now_ns + repeat_ns_;
    json m = a.message;
    m["repeat"] = a.repeats;
    m["requires_ack"] = true;
    out.push_back(std::move(m));
  }
  return out;
}

json AlertBook::active_json() const {
  json out = json::array();
  for (const auto& [code, a] : active_) {
    json m = a.message;
    m["requires_ack"] = a.needs_ack && !a.acknowledged;
    m["acknowledged"] = a.acknowledged;
    if (a.acknowledged) m["acknowledged_by"] = a.acknowledged_by;
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace scorpion::server::alerts
