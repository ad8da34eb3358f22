#pragma once

#include <cstdint>
#include <string>

namespace scorpion::server::missionlog {

// events.csv of a dive: what happened, one row each, with both clocks: commands and their
// answers (who held the lease), arming and mode changes, alerts raised, re-graded, cleared and
// acknowledged, and who pilots. Pure; the columns are documented in docs/missionlog.md.
class EventCsv {
 public:
  struct Event {
    std::int64_t t_utc_us = 0;
    std::int64_t t_mono_ns = 0;
    std::string kind;      // command, state, alert, alert_ack, pilot, log
    std::string code;      // the alert's code, the command's name, the mode
    std::string severity;  // alerts: info, warning, critical
    std::string detail;    // armed/disarmed, active/cleared, ok/refused, ...
    std::string who;       // who sent it or holds the lease; empty when the vehicle did
    std::string message;
  };

  [[nodiscard]] static std::string header();
  static void append_row(std::string& out, const Event& e);
};

}  // namespace scorpion::server::missionlog
