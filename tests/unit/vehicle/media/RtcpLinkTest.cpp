#include "vehicle/media/RtcpLink.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "vehicle/core/ManualClock.hpp"
#include "vehicle/media/RtcpFeedback.hpp"

using scorpion::vehicle::core::ManualClock;
using scorpion::vehicle::media::RtcpFeedback;
using scorpion::vehicle::media::RtcpLink;

namespace {

// A stand-in for Janus's RTCP port on 127.0.0.1: receives the link's reports and answers to
// where they came from, as the streaming plugin does.
class FakeServer {
 public:
  FakeServer() {
    fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) throw std::runtime_error("bind");
    socklen_t len = sizeof a;
    getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~FakeServer() { close(fd_); }
  FakeServer(const FakeServer&) = delete;
  FakeServer& operator=(const FakeServer&) = delete;
  [[nodiscard]] int port() const { return port_; }

  // The next datagram (waits up to 5 s); empty when none came.
  std::vector<std::uint8_t> receive() {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, 5000) <= 0) return {};
    std::array<std::uint8_t, 1500> buf{};
    socklen_t len = sizeof peer_;
    const ssize_t n =
        recvfrom(fd_, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&peer_), &len);
    return n > 0 ? std::vector<std::uint8_t>(buf.begin(), buf.begin() + n)
                 : std::vector<std::uint8_t>{};
  }
  void answer(const std::vector<std::uint8_t>& d) {
    sendto(fd_, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&peer_), sizeof peer_);
  }

 private:
  int fd_ = -1;
  int port_ = 0;
  sockaddr_in peer_{};
};

template <typename F>
bool eventually(F f) {
  for (int i = 0; i < 500; ++i) {
    if (f()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace

TEST(RtcpLink, ReportsToTheServerAndTurnsItsPliAndFirIntoKeyframeRequests) {
  FakeServer server;
  ManualClock clock;
  std::atomic<int> keyframes{0};
  RtcpLink link(
      "127.0.0.1", server.port(), clock, [] { return 0xabcdef01U; }, [&] { ++keyframes; });

  const auto report = server.receive();  // the report that lets the server find us
  const auto parsed = RtcpFeedback::parse(report);
  EXPECT_EQ(parsed.error, "");
  EXPECT_EQ(parsed.packets, 2);
  ASSERT_GE(report.size(), 8U);
  EXPECT_EQ(report[4], 0xab);  // our SSRC
  EXPECT_TRUE(eventually([&] { return link.counters().reports_sent == 1; }));

  server.answer(RtcpFeedback::pli(1, 0xabcdef01U));
  EXPECT_TRUE(eventually([&] { return keyframes == 1; }));
  server.answer(RtcpFeedback::fir(1, 0xabcdef01U, 4));
  server.answer(RtcpFeedback::fir(1, 0xabcdef01U, 4));  // repeated: the same request
  server.answer({0x81, 206, 0, 9});                     // garbage
  EXPECT_TRUE(eventually([&] { return link.counters().malformed == 1; }));
  const auto c = link.counters();
  EXPECT_EQ(c.datagrams, 4U);
  EXPECT_EQ(c.pli, 1U);
  EXPECT_EQ(c.fir, 2U);
  EXPECT_EQ(c.keyframe_requests, 2U);
  EXPECT_EQ(keyframes, 2);
  EXPECT_NE(c.error.find("RTCP from 127.0.0.1:" + std::to_string(server.port())), std::string::npos)
      << c.error;
}

TEST(RtcpLink, ReportsAgainEverySecondOfTheClock) {
  FakeServer server;
  ManualClock clock;
  RtcpLink link(
      "127.0.0.1", server.port(), clock, [] { return 7U; }, [] {});
  ASSERT_FALSE(server.receive().empty());
  clock.advance_ns(999'000'000);
  std::this_thread::sleep_for(std::chrono::milliseconds(250));  // two turns of its loop
  EXPECT_EQ(link.counters().reports_sent, 1U);
  clock.advance_ns(1'000'000);
  EXPECT_FALSE(server.receive().empty());
  EXPECT_TRUE(eventually([&] { return link.counters().reports_sent == 2; }));
}

TEST(RtcpLink, SendsNothingBeforeTheStreamHasAnSsrc) {
  FakeServer server;
  ManualClock clock;
  std::atomic<std::uint32_t> ssrc{0};
  RtcpLink link(
      "127.0.0.1", server.port(), clock, [&] { return ssrc.load(); }, [] {});
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  EXPECT_EQ(link.counters().reports_sent, 0U);
  ssrc = 9;
  EXPECT_FALSE(server.receive().empty());
}

TEST(RtcpLink, AnUnresolvableHostIsRefusedNamingIt) {
  ManualClock clock;
  try {
    RtcpLink link(
        "no-such-host.invalid", 5005, clock, [] { return 1U; }, [] {});
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-host.invalid:5005"), std::string::npos)
        << e.what();
  }
}
