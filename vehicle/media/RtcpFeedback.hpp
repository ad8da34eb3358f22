#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace scorpion::vehicle::media {

// The keyframe requests in one RTCP datagram from a media server (Janus relays its viewers'
// picture-loss feedback to the RTP source this way): RFC 4585 PLI and RFC 5104 FIR, read out of
// an RFC 3550 compound packet without trusting any length in it, and which of them are new
// requests (a FIR repeated with the same sequence number is the same request). Pure code, no
// sockets; not thread-safe (one receiving thread).
class RtcpFeedback {
 public:
  struct Fir {
    std::uint32_t media_ssrc = 0;  // the stream asked to send a keyframe
    std::uint8_t seq = 0;          // repeated with the same number = the same request
  };
  struct Parsed {
    int packets = 0;  // RTCP packets in the compound packet, of any type
    int pli = 0;      // PLI packets
    std::vector<Fir> firs;
    std::string error;  // empty when the whole datagram was well-formed RTCP
  };

  // Parses every packet of a compound datagram; a malformed packet stops the walk with error
  // set, and what came before it still counts.
  [[nodiscard]] static Parsed parse(std::span<const std::uint8_t> datagram);

  // How many new keyframe requests parsed holds: each PLI, and each FIR whose sequence number
  // differs from the last one seen for its SSRC (RFC 5104 4.3.1.2: a repetition is no new
  // request).
  int new_requests(const Parsed& parsed);

  // An empty receiver report (RC = 0) and an SDES CNAME from ssrc: the smallest valid RTCP
  // compound packet (RFC 3550 6.1), sent to the server's RTCP port so that it learns where to
  // send its feedback.
  [[nodiscard]] static std::vector<std::uint8_t> empty_report(std::uint32_t ssrc,
                                                              const std::string& cname);

  // RFC 4585 6.3.1 / RFC 5104 4.3.1 packets, as a media server sends them (for tests and tools).
  [[nodiscard]] static std::vector<std::uint8_t> pli(std::uint32_t sender_ssrc,
                                                     std::uint32_t media_ssrc);
  [[nodiscard]] static std::vector<std::uint8_t> fir(std::uint32_t sender_ssrc,
                                                     std::uint32_t media_ssrc, std::uint8_t seq);

 private:
  std::map<std::uint32_t, std::uint8_t> last_fir_seq_;
};

}  // namespace scorpion::vehicle::media
