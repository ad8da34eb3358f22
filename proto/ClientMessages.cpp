#include "proto/ClientMessages.hpp"

#include <charconv>

#include "proto/ProtocolVersion.hpp"

namespace scorpion::proto {

using vehicle::control::PilotInput;

bool protocol_compatible(std::string_view version) {
  int major = -1;
  const auto dot = version.find('.');
  const auto head = version.substr(0, dot);
  const auto [p, ec] = std::from_chars(head.data(), head.data() + head.size(), major);
  return ec == std::errc() && p == head.data() + head.size() && major == kProtocolMajor;
}

bool read_input_fields(FieldReader& r, PilotInput& out) {
  long long seq = 0;
  r.integer("seq", seq, true, 0, 9'007'199'254'740'991LL);  // JSON-safe integers only
  double t_client = 0;
  r.number("t_client_ms", t_client, false, -1e18, 1e18);
  const auto* axes = r.array("axes", true, PilotInput::kMaxAxes);
  const auto* buttons = r.array("buttons", false, PilotInput::kMaxButtons);
  if (!r.ok()) return false;
  out.seq = seq;
  out.t_client_ms = t_client;
  out.axis_count = static_cast<int>(axes->size());
  for (std::size_t i = 0; i < axes->size(); ++i) {
    const auto& v = (*axes)[i];
    const std::string field = r.path("axes") + "[" + std::to_string(i) + "]";
    if (!v.is_number()) {
      r.fail("bad_type", field, "field '" + field + "' must be a number, got " + json_type_name(v));
      return false;
    }
    const double d = v.get<double>();
    if (!(d >= -1.0 && d <= 1.0)) {
      r.fail("out_of_range", field, "field '" + field + "' is " + v.dump() + ", allowed -1 to 1");
      return false;
    }
    out.axes[i] = d;
  }
  out.button_count = buttons ? static_cast<int>(buttons->size()) : 0;
  for (std::size_t i = 0; buttons && i < buttons->size(); ++i) {
    const auto& v = (*buttons)[i];
    const std::string field = r.path("buttons") + "[" + std::to_string(i) + "]";
    double d = 0;
    if (v.is_boolean()) {
      d = v.get<bool>() ? 1.0 : 0.0;
    } else if (v.is_number()) {
      d = v.get<double>();
      if (!(d >= 0.0 && d <= 1.0)) {
        r.fail("out_of_range", field, "field '" + field + "' is " + v.dump() + ", allowed 0 to 1");
        return false;
      }
    } else {
      r.fail(
          "bad_type", field,
          "field '" + field + "' must be a number in 0..1 or a boolean, got " + json_type_name(v));
      return false;
    }
    out.buttons[i] = d;
  }
  return true;
}

bool read_mode_field(FieldReader& r, vehicle::control::ControlMode& out) {
  std::string mode;
  if (!r.string("mode", mode, true, 32)) return false;
  const auto m = vehicle::control::control_mode_from_string(mode);
  if (!m) {
    // The list comes from the modes' own table, so a new mode is never missing from it.
    std::string known;
    for (const auto& entry : vehicle::control::kControlModeNames) {
      known += (known.empty() ? "" : ", ") + std::string(entry.second);
    }
    r.fail("unknown_mode", r.path("mode"), "mode '" + mode + "' is not known; use one of " + known);
    return false;
  }
  out = *m;
  return true;
}

namespace {

template <typename Msg>
ClientMessage finish(FieldReader& r, Msg msg) {
  if (!r.ok()) return *r.error();
  return msg;
}

}  // namespace

ClientMessage parse_client_message(std::string_view text, std::int64_t* error_id) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) {
    return FieldError{"bad_json", "the message is not valid JSON; send one JSON object per frame",
                      ""};
  }
  FieldReader r(j);
  if (!r.ok()) return *r.error();
  long long id = 0;
  if (j.contains("id")) r.integer("id", id, false, 0, 9'007'199'254'740'991LL);
  if (error_id != nullptr) *error_id = id;
  std::string type;
  r.string("type", type, true, 32);
  if (!r.ok()) return *r.error();

  if (type == "input") {
    InputMsg m;
    read_input_fields(r, m.input);
    return finish(r, m);
  }
  if (type == "hello") {
    HelloMsg m;
    std::string role;
    r.string("protocol", m.protocol, true, 16);
    r.string("role", role, true, 16);
    r.string("name", m.name, false, 64);
    if (r.ok() && role != "pilot" && role != "observer") {
      r.fail("out_of_range", "role", "role '" + role + "' is not known; use pilot or observer");
    }
    if (r.ok() && !protocol_compatible(m.protocol)) {
      r.fail(
          "protocol_mismatch", "protocol",
          "protocol '" + m.protocol + "' is not supported; this server speaks " + kProtocolVersion);
    }
    m.role = role == "pilot" ? Role::kPilot : Role::kObserver;
    return finish(r, m);
  }
  if (type == "arm") return finish(r, ArmMsg{id});
  if (type == "disarm") return finish(r, DisarmMsg{id});
  if (type == "release_pilot") return finish(r, ReleasePilotMsg{id});
  if (type == "request_pilot") {
    std::string ignored;  // the console sends its name; the session's name is used
    r.string("name", ignored, false, 64);
    return finish(r, RequestPilotMsg{id});
  }
  if (type == "grant_pilot" || type == "deny_pilot") {
    AnswerPilotMsg m;
    m.id = id;
    m.grant = type == "grant_pilot";
    long long request = 0;
    if (r.ok() && !j.contains("request_id")) {
      r.fail("missing_field", "request_id",
             "field 'request_id' is missing: the id of the request to answer (pilot_lease lists "
             "them)");
    }
    r.integer("request_id", request, true, 1, 9'007'199'254'740'991LL);
    m.request_id = static_cast<std::uint64_t>(request);
    return finish(r, m);
  }
  if (type == "set_mode") {
    SetModeMsg m{id, {}};
    read_mode_field(r, m.mode);
    return finish(r, m);
  }
  if (type == "set_thruster") {
    SetThrusterMsg m;
    m.id = id;
    long long thruster = 0;
    r.integer("thruster", thruster, true, 0, 63);
    r.boolean("enabled", m.enabled, true);
    m.thruster = static_cast<int>(thruster);
    return finish(r, m);
  }
  if (type == "set_parameter") {
    SetParameterMsg m;
    m.id = id;
    r.string("name", m.name, true, 64);
    if (r.ok() && !j.contains("value")) {
      r.fail("missing_field", "value", "field 'value' is missing: the parameter's new value");
    }
    if (r.ok()) m.value = j["value"];
    return finish(r, m);
  }
  if (type == "set_preprocess" || type == "set_yolo") {
    SetPerceptionMsg m;
    m.id = id;
    m.what =
        type == "set_yolo" ? SetPerceptionMsg::What::kYolo : SetPerceptionMsg::What::kPreprocess;
    r.string("camera", m.camera, true, 32);
    if (r.ok() && (!j.contains("settings") || !j["settings"].is_object())) {
      r.fail(j.contains("settings") ? "bad_type" : "missing_field", "settings",
             "field 'settings' must be an object of " +
                 std::string(type == "set_yolo" ? "model" : "pre-processing") +
                 " settings, as PUT /api/v1/perception/{camera}/" +
                 (type == "set_yolo" ? "yolo" : "preprocess") + " takes");
    }
    if (r.ok()) m.settings = j["settings"];
    return finish(r, m);
  }
  return FieldError{
      "unknown_type",
      "message type '" + type +
          "' is not known; use hello, input, arm, disarm, set_mode, set_thruster, "
          "set_parameter, set_preprocess, set_yolo, release_pilot, request_pilot, grant_pilot "
          "or deny_pilot",
      "type"};
}

}  // namespace scorpion::proto
