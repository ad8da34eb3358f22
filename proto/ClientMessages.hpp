#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "proto/FieldReader.hpp"
#include "vehicle/control/ControlMode.hpp"
#include "vehicle/control/PilotInput.hpp"

namespace scorpion::proto {

enum class Role { kPilot, kObserver };

struct HelloMsg {
  std::string protocol;
  Role role = Role::kObserver;
  std::string name;
};
struct InputMsg {
  vehicle::control::PilotInput input;
};
struct ArmMsg {
  std::int64_t id = 0;
};
struct DisarmMsg {
  std::int64_t id = 0;
};
struct SetModeMsg {
  std::int64_t id = 0;
  vehicle::control::ControlMode mode = vehicle::control::ControlMode::kManual;
};
struct ReleasePilotMsg {
  std::int64_t id = 0;
};
// request_pilot: ask the pilot for the seat (one pending request per session).
struct RequestPilotMsg {
  std::int64_t id = 0;
};
// grant_pilot / deny_pilot: the pilot's answer to a pending request.
struct AnswerPilotMsg {
  std::int64_t id = 0;
  bool grant = false;
  std::uint64_t request_id = 0;
};
struct SetThrusterMsg {
  std::int64_t id = 0;
  int thruster = 0;  // output index, from 0 in layout order
  bool enabled = true;
};
struct SetParameterMsg {
  std::int64_t id = 0;
  std::string name;  // "section.key", see GET /api/v1/parameters
  nlohmann::json value;
};

// set_preprocess / set_yolo: a camera's live perception settings, the same object as the body
// of PUT /api/v1/perception/{camera}/preprocess or .../yolo (checked where REST checks it).
struct SetPerceptionMsg {
  enum class What { kPreprocess, kYolo };
  std::int64_t id = 0;
  What what = What::kPreprocess;
  std::string camera;
  nlohmann::json settings;  // an object
};

using ClientMessage = std::variant<FieldError, HelloMsg, InputMsg, ArmMsg, DisarmMsg, SetModeMsg,
                                   ReleasePilotMsg, RequestPilotMsg, AnswerPilotMsg, SetThrusterMsg,
                                   SetParameterMsg, SetPerceptionMsg>;

// Parses one WebSocket text frame; a FieldError says which field was wrong and why.
// `id` (when present and an integer) is returned in error_id so the error can echo it.
ClientMessage parse_client_message(std::string_view text, std::int64_t* error_id = nullptr);

// The fields of an input snapshot (WebSocket `input` and REST POST /input share them).
bool read_input_fields(FieldReader& r, vehicle::control::PilotInput& out);
// The `mode` field of set_mode and PUT /mode.
bool read_mode_field(FieldReader& r, vehicle::control::ControlMode& out);
// The protocol version a client sent is compatible when its major part matches ours.
bool protocol_compatible(std::string_view version);

}  // namespace scorpion::proto
