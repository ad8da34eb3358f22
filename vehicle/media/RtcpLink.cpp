#include "vehicle/media/RtcpLink.hpp"

#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace scorpion::vehicle::media {

namespace {

constexpr std::int64_t kReportIntervalNs = 1'000'000'000;
constexpr int kPollMs = 100;  // how long stopping can take

}  // namespace

RtcpLink::RtcpLink(const std::string& host, int port, const core::Clock& clock, SsrcSource ssrc,
                   OnKeyframe on_keyframe)
    : clock_(clock),
      ssrc_(std::move(ssrc)),
      on_keyframe_(std::move(on_keyframe)),
      where_(host + ":" + std::to_string(port)) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (const int rc = getaddrinfo(host.c_str(), service.c_str(), &hints, &found); rc != 0)
    throw std::runtime_error("the RTCP link to " + where_ + ": cannot resolve '" + host +
                             "': " + gai_strerror(rc));
  fd_ = socket(found->ai_family, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  // Connected: only datagrams from the server's RTCP port come in.
  const bool ok = fd_ >= 0 && connect(fd_, found->ai_addr, found->ai_addrlen) == 0;
  const int err = errno;
  freeaddrinfo(found);
  if (!ok) {
    if (fd_ >= 0) close(fd_);
    throw std::runtime_error("the RTCP link to " + where_ + ": " + std::strerror(err));
  }
  sockaddr_storage local{};
  socklen_t len = sizeof local;
  if (getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &len) == 0) {
    local_port_ = local.ss_family == AF_INET6
                      ? ntohs(reinterpret_cast<sockaddr_in6*>(&local)->sin6_port)
                      : ntohs(reinterpret_cast<sockaddr_in*>(&local)->sin_port);
  }
  thread_ = std::thread([this] { run(); });
}

RtcpLink::~RtcpLink() {
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
  close(fd_);
}

RtcpLink::Counters RtcpLink::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

void RtcpLink::note_error(const std::string& what) {
  std::lock_guard lock(mutex_);
  counters_.error = what;
}

void RtcpLink::run() {
  std::int64_t next_report = clock_.now_mono_ns();
  while (!stopping_) {
    const std::int64_t now = clock_.now_mono_ns();
    if (now >= next_report) {
      if (const std::uint32_t ssrc = ssrc_(); ssrc != 0) {
        send_report(ssrc);
        next_report = now + kReportIntervalNs;
      }
    }
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, kPollMs) > 0) receive();
  }
}

void RtcpLink::send_report(std::uint32_t ssrc) {
  const auto report = RtcpFeedback::empty_report(ssrc, "scorpiond");
  if (send(fd_, report.data(), report.size(), MSG_DONTWAIT) < 0) {
    // ECONNREFUSED: the server's port was closed when the last report arrived (Janus down or
    // the mountpoint not made yet); the next report tries again.
    note_error("sending the RTCP report to " + where_ + ": " + std::strerror(errno));
    return;
  }
  std::lock_guard lock(mutex_);
  ++counters_.reports_sent;
}

void RtcpLink::receive() {
  std::array<std::uint8_t, 1500> buf{};
  const ssize_t n = recv(fd_, buf.data(), buf.size(), MSG_DONTWAIT);
  if (n < 0) {
    if (errno != EAGAIN && errno != EWOULDBLOCK)
      note_error("receiving RTCP from " + where_ + ": " + std::strerror(errno));
    return;
  }
  const auto parsed = RtcpFeedback::parse(std::span(buf.data(), static_cast<std::size_t>(n)));
  const int requests = feedback_.new_requests(parsed);
  {
    std::lock_guard lock(mutex_);
    ++counters_.datagrams;
    counters_.pli += static_cast<std::uint64_t>(parsed.pli);
    counters_.fir += parsed.firs.size();
    counters_.keyframe_requests += static_cast<std::uint64_t>(requests);
    if (!parsed.error.empty()) {
      ++counters_.malformed;
      counters_.error = "RTCP from " + where_ + ": " + parsed.error;
    }
  }
  if (requests > 0) on_keyframe_();
}

}  // namespace scorpion::vehicle::media
