#include <gtest/gtest.h>

#include "proto/ClientMessages.hpp"

using namespace scorpion::proto;

namespace {
FieldError error_of(std::string_view text) {
  const auto m = parse_client_message(text);
  const auto* e = std::get_if<FieldError>(&m);
  return e ? *e : FieldError{"none", "", ""};
}
}  // namespace

TEST(ClientMessages, ParsesAFullInputSnapshot) {
  const auto m = parse_client_message(
      R"({"type":"input","seq":42,"t_client_ms":1.5,"axes":[0,-1,0.5,1],"buttons":[0,1,true,0.25]})");
  const auto* in = std::get_if<InputMsg>(&m);
  ASSERT_NE(in, nullptr);
  EXPECT_EQ(in->input.seq, 42);
  EXPECT_EQ(in->input.axis_count, 4);
  EXPECT_DOUBLE_EQ(in->input.axes[1], -1.0);
  EXPECT_EQ(in->input.button_count, 4);
  EXPECT_TRUE(in->input.pressed(1));
  EXPECT_TRUE(in->input.pressed(2));
  EXPECT_FALSE(in->input.pressed(3));
}

TEST(ClientMessages, NamesTheFieldThatIsWrong) {
  EXPECT_EQ(error_of("{nope").code, "bad_json");
  EXPECT_EQ(error_of("42").code, "bad_type");
  EXPECT_EQ(error_of(R"({"seq":1})").field, "type");
  EXPECT_EQ(error_of(R"({"type":"teleport"})").code, "unknown_type");
  const auto e = error_of(R"({"type":"input","seq":1,"axes":[0,0,"x"]})");
  EXPECT_EQ(e.code, "bad_type");
  EXPECT_EQ(e.field, "axes[2]");
  EXPECT_NE(e.message.find("axes[2]"), std::string::npos);
  EXPECT_EQ(error_of(R"({"type":"input","seq":-1,"axes":[]})").code, "out_of_range");
  EXPECT_EQ(error_of(R"({"type":"input","seq":1.5,"axes":[]})").code, "bad_type");
  EXPECT_EQ(error_of(R"({"type":"input","seq":1,"axes":[1.01]})").field, "axes[0]");
  EXPECT_EQ(error_of(R"({"type":"input","seq":1,"axes":[0],"buttons":[2]})").field, "buttons[0]");
  EXPECT_EQ(error_of(R"({"type":"set_mode","mode":"x"})").code, "unknown_mode");
  // The list names every mode, from the modes' own table.
  for (const auto& [mode, name] : scorpion::vehicle::control::kControlModeNames) {
    EXPECT_NE(error_of(R"({"type":"set_mode","mode":"x"})").message.find(std::string(name)),
              std::string::npos)
        << name;
  }
  EXPECT_EQ(error_of(R"({"type":"hello","protocol":"2.0","role":"pilot"})").code,
            "protocol_mismatch");
  EXPECT_EQ(error_of(R"({"type":"hello","protocol":"1.0","role":"pilot","name":")" +
                     std::string(100, 'n') + "\"}")
                .field,
            "name");
}

TEST(ClientMessages, EchoesTheIdOfARefusedCommand) {
  std::int64_t id = 0;
  parse_client_message(R"({"type":"set_mode","id":77})", &id);
  EXPECT_EQ(id, 77);
}

TEST(ClientMessages, ProtocolCompatibilityIsByMajorVersion) {
  EXPECT_TRUE(protocol_compatible("1.0"));
  EXPECT_TRUE(protocol_compatible("1.7"));
  EXPECT_TRUE(protocol_compatible("1"));
  EXPECT_FALSE(protocol_compatible("2.0"));
  EXPECT_FALSE(protocol_compatible("one"));
  EXPECT_FALSE(protocol_compatible(""));
}

TEST(ClientMessages, ParsesTheThrusterAndParameterCommands) {
  const auto t =
      parse_client_message(R"({"type":"set_thruster","id":3,"thruster":2,"enabled":false})");
  const auto* st = std::get_if<SetThrusterMsg>(&t);
  ASSERT_NE(st, nullptr);
  EXPECT_EQ(st->id, 3);
  EXPECT_EQ(st->thruster, 2);
  EXPECT_FALSE(st->enabled);
  const auto p =
      parse_client_message(R"({"type":"set_parameter","name":"pid.depth_kp","value":12.5})");
  const auto* sp = std::get_if<SetParameterMsg>(&p);
  ASSERT_NE(sp, nullptr);
  EXPECT_EQ(sp->name, "pid.depth_kp");
  EXPECT_DOUBLE_EQ(sp->value.get<double>(), 12.5);

  EXPECT_EQ(error_of(R"({"type":"set_thruster","thruster":-1,"enabled":true})").field, "thruster");
  EXPECT_EQ(error_of(R"({"type":"set_thruster","thruster":1,"enabled":"yes"})").field, "enabled");
  EXPECT_EQ(error_of(R"({"type":"set_parameter","name":"pid.depth_kp"})").code, "missing_field");
  EXPECT_EQ(error_of(R"({"type":"set_parameter","value":1})").field, "name");
}

TEST(ClientMessages, KnowsTheThrustModes) {
  for (const char* mode : {"constant_thrust", "incremental_thrust"}) {
    const auto m =
        parse_client_message(std::string(R"({"type":"set_mode","mode":")") + mode + "\"}");
    const auto* sm = std::get_if<SetModeMsg>(&m);
    ASSERT_NE(sm, nullptr) << mode;
    EXPECT_EQ(to_string(sm->mode), mode);
  }
}

TEST(ClientMessages, ParsesTheHandOverMessagesAndNamesTheirFields) {
  const auto req = parse_client_message(R"({"type":"request_pilot","id":3,"name":"olga"})");
  ASSERT_NE(std::get_if<RequestPilotMsg>(&req), nullptr);
  EXPECT_EQ(std::get<RequestPilotMsg>(req).id, 3);
  const auto grant = parse_client_message(R"({"type":"grant_pilot","id":4,"request_id":12})");
  ASSERT_NE(std::get_if<AnswerPilotMsg>(&grant), nullptr);
  EXPECT_TRUE(std::get<AnswerPilotMsg>(grant).grant);
  EXPECT_EQ(std::get<AnswerPilotMsg>(grant).request_id, 12U);
  const auto deny = parse_client_message(R"({"type":"deny_pilot","request_id":1})");
  ASSERT_NE(std::get_if<AnswerPilotMsg>(&deny), nullptr);
  EXPECT_FALSE(std::get<AnswerPilotMsg>(deny).grant);
  const auto missing = error_of(R"({"type":"grant_pilot"})");
  EXPECT_EQ(missing.code, "missing_field");
  EXPECT_EQ(missing.field, "request_id");
  EXPECT_NE(missing.message.find("pilot_lease"), std::string::npos) << "says where ids are";
  EXPECT_EQ(error_of(R"({"type":"deny_pilot","request_id":"7"})").code, "bad_type");
  EXPECT_EQ(error_of(R"({"type":"deny_pilot","request_id":0})").code, "out_of_range");
  EXPECT_EQ(error_of(R"({"type":"request_pilot","name":5})").field, "name");
  EXPECT_NE(error_of(R"({"type":"teleport"})").message.find("request_pilot"), std::string::npos);
}
