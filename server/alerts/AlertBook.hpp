#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "proto/FieldReader.hpp"
#include "vehicle/control/ControlEvent.hpp"

namespace scorpion::server::alerts {

// The alerts as every console sees them: the history (newest last, bounded), the conditions in
// force by code (the supervisor's; one-off events are history only), which of them wait for the
// pilot's acknowledgement, and when an unacknowledged critical one is due to be announced again.
// Pure: times are passed in.
//   raised (critical) -> announced, repeated every repeat_s until acknowledged;
//   acknowledged -> silent, still in force until its condition clears;
//   cleared -> out of force (the history keeps both).
class AlertBook {
 public:
  static constexpr std::size_t kHistory = 200;

  explicit AlertBook(double repeat_s) : repeat_ns_(static_cast<std::int64_t>(repeat_s * 1e9)) {}
  void set_repeat_s(double s) { repeat_ns_ = static_cast<std::int64_t>(s * 1e9); }

  // Records an alert event; returns the `alert` message to send every client.
  nlohmann::json record(const vehicle::control::ControlEvent& e, std::int64_t now_ns);
  // The pilot acknowledges alert `id` (any alert of the same code in force is the same alert):
  // the `alert_ack` message for every client, or why not (unknown id, nothing to acknowledge).
  std::optional<proto::FieldError> acknowledge(std::uint64_t id, const std::string& by,
                                               std::int64_t now_ns, std::int64_t now_utc_us,
                                               nlohmann::json& message);
  // Announcements due at now (each an `alert` message with repeat > 0).
  std::vector<nlohmann::json> due_repeats(std::int64_t now_ns);

  [[nodiscard]] const std::deque<nlohmann::json>& history() const { return history_; }
  // The alerts in force, oldest first, each with its acknowledgement.
  [[nodiscard]] nlohmann::json active_json() const;
  [[nodiscard]] std::uint64_t last_id() const { return next_id_ - 1; }

 private:
  struct Active {
    nlohmann::json message;  // the alert message that raised (or last re-graded) it
    bool needs_ack = false;
    bool acknowledged = false;
    std::string acknowledged_by;
    int repeats = 0;
    std::int64_t next_repeat_ns = 0;
  };

  std::int64_t repeat_ns_;
  std::uint64_t next_id_ = 1;
  std::deque<nlohmann::json> history_;
  std::map<std::string, Active> active_;
};

}  // namespace scorpion::server::alerts
