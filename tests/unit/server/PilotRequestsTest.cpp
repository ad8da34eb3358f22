#include <gtest/gtest.h>

#include "server/PilotLease.hpp"
#include "server/PilotRequests.hpp"

using scorpion::server::PilotLease;
using scorpion::server::PilotRequest;
using scorpion::server::PilotRequests;
using scorpion::server::RequestOutcome;

namespace {
constexpr std::int64_t kS = 1'000'000'000;
}

TEST(PilotRequests, OnePerSessionAskingAgainRenewsItInPlace) {
  PilotRequests q(30 * kS);
  PilotRequest a, b, again;
  ASSERT_FALSE(q.add(7, "", "olga", 1 * kS, 1'000'000, a));
  ASSERT_FALSE(q.add(8, "", "bob", 2 * kS, 2'000'000, b));
  EXPECT_NE(a.id, b.id);
  EXPECT_EQ(a.expires_ns, 31 * kS);
  EXPECT_EQ(a.expires_utc_us, 31'000'000);
  ASSERT_FALSE(q.add(7, "", "olga", 10 * kS, 10'000'000, again));
  EXPECT_EQ(again.id, a.id);
  EXPECT_EQ(again.expires_ns, 40 * kS);
  ASSERT_EQ(q.pending().size(), 2U);
  EXPECT_EQ(q.pending().front().id, a.id) << "the renewed request keeps its place";
  EXPECT_EQ(q.pending().front().t_utc_us, 1'000'000) << "and the time it first asked";
}

TEST(PilotRequests, RestRequestsAreOnePerToken) {
  PilotRequests q(30 * kS);
  PilotRequest a, b, c;
  ASSERT_FALSE(q.add(0, "tok-a", "script", 0, 0, a));
  ASSERT_FALSE(q.add(0, "tok-a", "script", kS, 0, b));
  ASSERT_FALSE(q.add(0, "tok-b", "other", kS, 0, c));
  EXPECT_EQ(a.id, b.id);
  EXPECT_NE(a.id, c.id);
  EXPECT_EQ(q.pending().size(), 2U);
  EXPECT_FALSE(q.cancel_session(0, "")) << "session 0 is no socket";
}

TEST(PilotRequests, ExpireAtTheTimeoutAndRememberTheOutcome) {
  PilotRequests q(30 * kS);
  PilotRequest a, b;
  ASSERT_FALSE(q.add(1, "", "a", 0, 0, a));
  ASSERT_FALSE(q.add(2, "", "b", 5 * kS, 0, b));
  EXPECT_TRUE(q.expire(30 * kS - 1).empty());
  const auto gone = q.expire(30 * kS);
  ASSERT_EQ(gone.size(), 1U);
  EXPECT_EQ(gone[0].id, a.id);
  EXPECT_EQ(q.outcome(a.id)->first, RequestOutcome::kExpired);
  EXPECT_NE(q.outcome(a.id)->second.find("30 s"), std::string::npos);
  EXPECT_EQ(q.outcome(b.id)->first, RequestOutcome::kPending);
  EXPECT_FALSE(q.outcome(999));
}

TEST(PilotRequests, CloseAndCancelTakeOnlyPendingOnes) {
  PilotRequests q(30 * kS);
  PilotRequest a, b;
  ASSERT_FALSE(q.add(1, "", "a", 0, 0, a));
  ASSERT_FALSE(q.add(2, "", "b", 0, 0, b));
  const auto denied = q.close(a.id, RequestOutcome::kDenied, "the pilot 'p' declined");
  ASSERT_TRUE(denied);
  EXPECT_EQ(denied->name, "a");
  EXPECT_FALSE(q.close(a.id, RequestOutcome::kGranted, "")) << "answered once only";
  EXPECT_EQ(q.outcome(a.id)->first, RequestOutcome::kDenied);
  EXPECT_EQ(q.outcome(a.id)->second, "the pilot 'p' declined");
  EXPECT_FALSE(q.cancel_session(1, "gone")) << "its request was answered already";
  ASSERT_TRUE(q.cancel_session(2, "gone"));
  EXPECT_EQ(q.outcome(b.id)->first, RequestOutcome::kCancelled);
  EXPECT_TRUE(q.empty());
}

TEST(PilotRequests, BoundedPendingAndHistory) {
  PilotRequests q(30 * kS);
  PilotRequest r;
  for (std::uint64_t s = 1; s <= PilotRequests::kMaxPending; ++s) {
    ASSERT_FALSE(q.add(s, "", "c", 0, 0, r));
  }
  const auto full = q.add(99, "", "late", 0, 0, r);
  ASSERT_TRUE(full);
  EXPECT_EQ(full->code, "too_many_requests");
  EXPECT_FALSE(q.add(1, "", "c", 0, 0, r)) << "renewing one that waits is still fine";
  const auto first = q.pending().front().id;
  for (std::size_t i = 0; i < PilotRequests::kHistory + 10; ++i) {
    q.close(q.pending().front().id, RequestOutcome::kDenied, "");
    ASSERT_FALSE(q.add(1000 + i, "", "c", 0, 0, r));
  }
  EXPECT_FALSE(q.outcome(first)) << "the oldest answers are forgotten";
  EXPECT_EQ(q.outcome(q.pending().front().id)->first, RequestOutcome::kPending);
}

TEST(PilotLease, HandOverMovesTheLeaseAndTellsWhoHadIt) {
  PilotLease l(30 * kS);
  ASSERT_FALSE(l.acquire_ws(1, "alice", 0, 0));
  EXPECT_EQ(l.hand_to_ws(2, "bob", 5 * kS, 5'000'000), 1U);
  EXPECT_FALSE(l.held_by_session(1));
  EXPECT_TRUE(l.held_by_session(2));
  EXPECT_EQ(l.info().name, "bob");
  EXPECT_EQ(l.info().session, 2U);
  EXPECT_EQ(l.info().since_utc_us, 5'000'000);
  EXPECT_EQ(l.idle_ns(7 * kS), 2 * kS) << "idle counts from the hand-over";
  EXPECT_EQ(l.hand_to_rest("tok", "script", 8 * kS, 0), 2U);
  EXPECT_FALSE(l.check_token("tok"));
  EXPECT_EQ(l.info().via, "rest");
  l.input_received(9 * kS);
  EXPECT_EQ(l.idle_ns(10 * kS), kS);
  EXPECT_EQ(l.hand_to_ws(3, "carol", 10 * kS, 0), 0U) << "a REST holder has no session";
  l.release_ws(3);
  EXPECT_EQ(l.idle_ns(100 * kS), 0);
}
