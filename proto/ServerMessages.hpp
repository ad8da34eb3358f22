#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "proto/FieldReader.hpp"
#include "vehicle/control/ControlEvent.hpp"
#include "vehicle/control/ControlSnapshot.hpp"

namespace scorpion::proto {

// Who holds the pilot lease, as every client is told.
struct PilotInfo {
  bool held = false;
  std::string name;
  std::string via;  // "ws" or "rest"
  std::int64_t since_utc_us = 0;
  std::uint64_t session = 0;  // the holder's /ws session (0: REST); named in pilot_lease only
};

nlohmann::json pilot_json(const PilotInfo& p);
// The telemetry message body (GET /telemetry); the WebSocket form adds "type".
nlohmann::json telemetry_json(const vehicle::control::ControlSnapshot& s, std::uint64_t seq,
                              const PilotInfo& pilot);
// GET /state.
nlohmann::json state_json(const vehicle::control::ControlSnapshot& s, const PilotInfo& pilot);
// The WebSocket `state` message.
nlohmann::json state_message(bool armed, vehicle::control::ControlMode mode, bool input_stale,
                             const PilotInfo& pilot, std::int64_t t_mono_ns, std::int64_t t_utc_us);
nlohmann::json alert_json(std::uint64_t id, const vehicle::control::ControlEvent& e);
// WebSocket error: {"type":"error", code, message, field[, id]}.
nlohmann::json ws_error(const FieldError& e, std::int64_t id = 0);
// REST error body: {"error": {code, message, field}}.
nlohmann::json rest_error(const FieldError& e);

}  // namespace scorpion::proto
