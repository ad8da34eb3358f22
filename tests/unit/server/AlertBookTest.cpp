// AlertBook: history and the alerts in force, repeats of an unacknowledged critical alert until
// the pilot acknowledges it, a re-graded alert needing a new acknowledgement, clearing.
#include <gtest/gtest.h>

#include "server/alerts/AlertBook.hpp"

using scorpion::server::alerts::AlertBook;
using scorpion::vehicle::control::ControlEvent;
using scorpion::vehicle::safety::AlertSeverity;

namespace {

ControlEvent alert(const char* code, AlertSeverity sev, bool active = true) {
  ControlEvent e;
  e.kind = ControlEvent::Kind::kAlert;
  e.severity = sev;
  e.set_code(code);
  e.set_message("what to do");
  e.condition = true;
  e.alert_active = active;
  return e;
}

constexpr std::int64_t kS = 1'000'000'000;

TEST(AlertBook, ACriticalAlertRepeatsUntilAcknowledged) {
  AlertBook book(5.0);
  const auto msg = book.record(alert("leak", AlertSeverity::kCritical), 0);
  EXPECT_EQ(msg["requires_ack"], true);
  EXPECT_EQ(msg["active"], true);
  const std::uint64_t id = msg["id"];
  EXPECT_TRUE(book.due_repeats(4 * kS).empty());
  auto r = book.due_repeats(5 * kS);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0]["repeat"], 1);
  EXPECT_EQ(r[0]["id"], id);
  EXPECT_EQ(book.due_repeats(10 * kS).at(0)["repeat"], 2);
  nlohmann::json ack;
  ASSERT_FALSE(book.acknowledge(id, "skipper", 11 * kS, 123, ack).has_value());
  EXPECT_EQ(ack["type"], "alert_ack");
  EXPECT_EQ(ack["by"], "skipper");
  EXPECT_TRUE(book.due_repeats(100 * kS).empty());
  const auto active = book.active_json();
  ASSERT_EQ(active.size(), 1u);
  EXPECT_EQ(active[0]["acknowledged"], true);
  EXPECT_EQ(active[0]["requires_ack"], false);
  // Cleared: out of force, both in the history.
  book.record(alert("leak", AlertSeverity::kInfo, false), 200 * kS);
  EXPECT_TRUE(book.active_json().empty());
  EXPECT_EQ(book.history().size(), 2u);
}

TEST(AlertBook, WarningsNeedNoAcknowledgementAndEscalationNeedsANewOne) {
  AlertBook book(1.0);
  const auto w = book.record(alert("hull_temperature", AlertSeverity::kWarning), 0);
  EXPECT_EQ(w["requires_ack"], false);
  nlohmann::json ack;
  const auto err = book.acknowledge(w["id"], "p", 0, 0, ack);
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->code, "not_needed");
  EXPECT_TRUE(book.due_repeats(10 * kS).empty());
  const auto c = book.record(alert("hull_temperature", AlertSeverity::kCritical), 20 * kS);
  EXPECT_EQ(c["requires_ack"], true);
  EXPECT_FALSE(book.acknowledge(c["id"], "p", 21 * kS, 0, ack).has_value());
  // An old id is not the alert in force any more.
  EXPECT_EQ(book.acknowledge(w["id"], "p", 22 * kS, 0, ack)->code, "unknown_alert");
}

TEST(AlertBook, EventsAreHistoryOnly) {
  AlertBook book(1.0);
  ControlEvent e = alert("pilot_lost", AlertSeverity::kCritical);
  e.condition = false;
  const auto msg = book.record(e, 0);
  EXPECT_FALSE(msg.contains("active"));
  EXPECT_EQ(msg["requires_ack"], false);
  EXPECT_TRUE(book.active_json().empty());
  EXPECT_TRUE(book.due_repeats(10 * kS).empty());
  EXPECT_EQ(book.history().size(), 1u);
}

TEST(AlertBook, TheHistoryIsBounded) {
  AlertBook book(5.0);
  for (int i = 0; i < 500; ++i) book.record(alert("x", AlertSeverity::kInfo), i);
  EXPECT_EQ(book.history().size(), AlertBook::kHistory);
  EXPECT_EQ(book.last_id(), 500u);
}

}  // namespace
