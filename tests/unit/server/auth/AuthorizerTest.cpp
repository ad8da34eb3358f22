#include "server/auth/Authorizer.hpp"

#include <gtest/gtest.h>

using scorpion::server::auth::Authorizer;
using scorpion::server::auth::Permission;
using scorpion::server::auth::Role;

TEST(Authorizer, DestructiveRoutesNeedThePilotOrAnAdmin) {
  for (const auto& [method, path] :
       std::vector<std::pair<const char*, const char*>>{{"DELETE", "/api/v1/recordings/dive-1.mp4"},
                                                        {"PUT", "/api/v1/parameters/pid.depth_kp"},
                                                        {"PUT", "/api/v1/thrusters/3"},
                                                        {"POST", "/api/v1/calibration/front/start"},
                                                        {"DELETE", "/api/v1/logs/dive-1"},
                                                        {"PUT", "/api/v1/sim/faults/leak"},
                                                        {"DELETE", "/api/v1/sim/faults/leak"},
                                                        {"POST", "/api/v1/alerts/12/ack"}}) {
    EXPECT_EQ(Authorizer::rest_permission(method, path), Permission::kDestructive) << path;
    EXPECT_TRUE(Authorizer::check(Role::kPilot, false, Permission::kDestructive, "x").allowed);
    EXPECT_TRUE(Authorizer::check(Role::kAdmin, false, Permission::kDestructive, "x").allowed);
    for (const Role r : {Role::kScript, Role::kObserver, Role::kManipulator}) {
      const auto d = Authorizer::check(r, false, Authorizer::rest_permission(method, path),
                                       std::string(method) + " " + path);
      EXPECT_FALSE(d.allowed) << path;
      EXPECT_EQ(d.http_status, 403);
      EXPECT_EQ(d.code, "forbidden");
      EXPECT_NE(d.message.find(path), std::string::npos) << d.message;
      EXPECT_NE(d.message.find("pilot or admin"), std::string::npos) << d.message;
    }
  }
  // Stopping the recording deletes nothing: a command, not a destructive action.
  EXPECT_EQ(Authorizer::rest_permission("DELETE", "/api/v1/recordings/active"),
            Permission::kCommand);
}

TEST(Authorizer, CommandsReadsAndPublicRoutes) {
  EXPECT_EQ(Authorizer::rest_permission("POST", "/api/v1/arm"), Permission::kCommand);
  EXPECT_EQ(Authorizer::rest_permission("POST", "/api/v1/pilot"), Permission::kCommand);
  EXPECT_EQ(Authorizer::rest_permission("PUT", "/api/v1/mode"), Permission::kCommand);
  EXPECT_EQ(Authorizer::rest_permission("POST", "/api/v1/recordings"), Permission::kCommand);
  EXPECT_EQ(Authorizer::rest_permission("GET", "/api/v1/state"), Permission::kRead);
  // The caliper reads a frame and moves nothing: observers may measure.
  EXPECT_EQ(Authorizer::rest_permission("POST", "/api/v1/measure"), Permission::kRead);
  EXPECT_EQ(Authorizer::rest_permission("GET", "/ws"), Permission::kRead);
  EXPECT_EQ(Authorizer::rest_permission("POST", "/api/v1/login"), Permission::kPublic);
  EXPECT_EQ(Authorizer::rest_permission("POST", "/api/v1/setup"), Permission::kPublic);
  // A route nobody listed yet is closed to observers: never open by accident.
  EXPECT_EQ(Authorizer::rest_permission("POST", "/api/v1/something/new"), Permission::kCommand);
  EXPECT_TRUE(Authorizer::check(Role::kScript, false, Permission::kCommand, "x").allowed);
  EXPECT_FALSE(Authorizer::check(Role::kObserver, false, Permission::kCommand, "x").allowed);
  EXPECT_FALSE(Authorizer::check(Role::kManipulator, false, Permission::kCommand, "x").allowed);
  EXPECT_TRUE(Authorizer::check(Role::kManipulator, false, Permission::kManipulate, "x").allowed);
  EXPECT_FALSE(Authorizer::check(Role::kScript, false, Permission::kManipulate, "x").allowed);
  EXPECT_TRUE(Authorizer::check(Role::kObserver, false, Permission::kRead, "x").allowed);
}

TEST(Authorizer, AnonymousObserversMayWatchButNeverPilot) {
  const auto closed =
      Authorizer::check(std::nullopt, false, Permission::kRead, "GET /api/v1/state");
  EXPECT_FALSE(closed.allowed);
  EXPECT_EQ(closed.http_status, 401);
  EXPECT_EQ(closed.code, "unauthenticated");
  EXPECT_NE(closed.message.find("/api/v1/login"), std::string::npos);
  EXPECT_TRUE(Authorizer::check(std::nullopt, true, Permission::kRead, "x").allowed);
  EXPECT_TRUE(Authorizer::check(std::nullopt, false, Permission::kPublic, "x").allowed);
  EXPECT_FALSE(Authorizer::check(std::nullopt, true, Permission::kCommand, "x").allowed);
  EXPECT_EQ(Authorizer::check(std::nullopt, true, Authorizer::ws_permission("hello_pilot"), "x")
                .http_status,
            401);
}

TEST(Authorizer, WebSocketMessages) {
  EXPECT_EQ(Authorizer::ws_permission("hello"), Permission::kRead);
  EXPECT_EQ(Authorizer::ws_permission("webrtc_start"), Permission::kRead);
  EXPECT_EQ(Authorizer::ws_permission("input"), Permission::kCommand);
  EXPECT_EQ(Authorizer::ws_permission("set_parameter"), Permission::kDestructive);
  EXPECT_EQ(Authorizer::ws_permission("set_thruster"), Permission::kDestructive);
  EXPECT_EQ(Authorizer::ws_permission("set_fault"), Permission::kDestructive);
  EXPECT_EQ(Authorizer::ws_permission("clear_fault"), Permission::kDestructive);
  EXPECT_EQ(Authorizer::ws_permission("ack_alert"), Permission::kDestructive);
  // Looking at what can be injected is reading.
  EXPECT_EQ(Authorizer::rest_permission("GET", "/api/v1/sim/faults"), Permission::kRead);
  EXPECT_EQ(Authorizer::ws_permission("no_such_type"), Permission::kCommand);
  EXPECT_EQ(Authorizer::roles_with(Permission::kCommand), "pilot, admin or script");
}
