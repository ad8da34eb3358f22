#include "proto/FaultMessages.hpp"

namespace scorpion::proto {

std::optional<FaultMessage> parse_fault_message(std::string_view text, std::int64_t& id) {
  // Cheap test first: most frames are input at 20-50 Hz.
  if (text.find("_fault\"") == std::string_view::npos &&
      text.find("\"ack_alert\"") == std::string_view::npos) {
    return std::nullopt;
  }
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string()) return std::nullopt;
  const std::string type = j["type"].get<std::string>();
  if (type != "set_fault" && type != "clear_fault" && type != "ack_alert") return std::nullopt;
  FieldReader r(j);
  long long req = 0;
  if (j.contains("id")) r.integer("id", req, false, 0, 9'007'199'254'740'991LL);
  id = req;
  if (type == "ack_alert") {
    long long alert = 0;
    r.integer("alert_id", alert, true, 1, 9'007'199'254'740'991LL);
    if (!r.ok()) return FaultMessage{*r.error()};
    return FaultMessage{AckAlertMsg{req, static_cast<std::uint64_t>(alert)}};
  }
  std::string fault;
  r.string("fault", fault, true, 32);
  if (!r.ok()) return FaultMessage{*r.error()};
  if (type == "clear_fault") return FaultMessage{ClearFaultMsg{req, fault}};
  return FaultMessage{SetFaultMsg{req, fault, j}};
}

}  // namespace scorpion::proto
