#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include <nlohmann/json.hpp>

#include "proto/FieldReader.hpp"

namespace scorpion::proto {

// set_fault: the body PUT /api/v1/sim/faults/{name} takes ("params", "camera"), checked where
// REST checks it (server/faults).
struct SetFaultMsg {
  std::int64_t id = 0;
  std::string fault;
  nlohmann::json body;  // the message itself
};
struct ClearFaultMsg {
  std::int64_t id = 0;
  std::string fault;
};
struct AckAlertMsg {
  std::int64_t id = 0;
  std::uint64_t alert_id = 0;
};

using FaultMessage = std::variant<FieldError, SetFaultMsg, ClearFaultMsg, AckAlertMsg>;

// The instructor's and the alert messages on /ws (set_fault, clear_fault, ack_alert); nullopt
// when the frame is none of them (the main parser takes it).
std::optional<FaultMessage> parse_fault_message(std::string_view text, std::int64_t& id);

}  // namespace scorpion::proto
