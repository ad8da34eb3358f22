#include "vehicle/media/RtcpFeedback.hpp"

#include <algorithm>

namespace scorpion::vehicle::media {

namespace {

constexpr std::uint8_t kReceiverReport = 201;
constexpr std::uint8_t kSourceDescription = 202;
constexpr std::uint8_t kPayloadSpecificFeedback = 206;  // RFC 4585 PSFB
constexpr int kFmtPli = 1;                              // RFC 4585 6.3.1
constexpr int kFmtFir = 4;                              // RFC 5104 4.3.1
constexpr std::size_t kHeader = 4;
constexpr std::size_t kFeedbackHeader = 12;  // header, sender SSRC, media SSRC
constexpr std::size_t kFirEntry = 8;         // SSRC, seq nr, 3 reserved bytes

std::uint32_t read32(std::span<const std::uint8_t> b, std::size_t at) {
  return (static_cast<std::uint32_t>(b[at]) << 24) | (static_cast<std::uint32_t>(b[at + 1]) << 16) |
         (static_cast<std::uint32_t>(b[at + 2]) << 8) | static_cast<std::uint32_t>(b[at + 3]);
}

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  out.push_back(static_cast<std::uint8_t>(v >> 24));
  out.push_back(static_cast<std::uint8_t>(v >> 16));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v));
}

// V=2, P=0, the 5-bit count/FMT, the type, and the length in 32-bit words minus one.
void put_header(std::vector<std::uint8_t>& out, int count, std::uint8_t type, std::size_t words) {
  out.push_back(static_cast<std::uint8_t>(0x80 | (count & 0x1f)));
  out.push_back(type);
  out.push_back(static_cast<std::uint8_t>((words - 1) >> 8));
  out.push_back(static_cast<std::uint8_t>(words - 1));
}

}  // namespace

RtcpFeedback::Parsed RtcpFeedback::parse(std::span<const std::uint8_t> datagram) {
  Parsed p;
  std::size_t at = 0;
  while (at < datagram.size()) {
    const std::size_t left = datagram.size() - at;
    if (left < kHeader) {
      p.error = "a truncated RTCP header at byte " + std::to_string(at);
      return p;
    }
    const std::uint8_t first = datagram[at];
    if ((first >> 6) != 2) {
      p.error = "RTCP version " + std::to_string(first >> 6) + " at byte " + std::to_string(at) +
                " (only version 2 exists)";
      return p;
    }
    const std::size_t size = (((static_cast<std::size_t>(datagram[at + 2]) << 8) |
                               static_cast<std::size_t>(datagram[at + 3])) +
                              1) *
                             4;
    if (size > left) {
      p.error = "an RTCP packet at byte " + std::to_string(at) + " says " + std::to_string(size) +
                " bytes but only " + std::to_string(left) + " are left";
      return p;
    }
    ++p.packets;
    const int fmt = first & 0x1f;
    const auto packet = datagram.subspan(at, size);
    if (datagram[at + 1] == kPayloadSpecificFeedback && (fmt == kFmtPli || fmt == kFmtFir)) {
      if (size < kFeedbackHeader) {
        p.error = "a feedback packet at byte " + std::to_string(at) + " of " +
                  std::to_string(size) + " bytes (at least 12)";
        return p;
      }
      if (fmt == kFmtPli) {
        ++p.pli;
      } else {
        // RFC 5104: the media SSRC field is unused; each FCI entry names a stream.
        for (std::size_t e = kFeedbackHeader; e + kFirEntry <= size; e += kFirEntry)
          p.firs.push_back({read32(packet, e), packet[e + 4]});
      }
    }
    at += size;
  }
  return p;
}

int RtcpFeedback::new_requests(const Parsed& parsed) {
  int n = parsed.pli;
  for (const auto& f : parsed.firs) {
    const auto [it, first] = last_fir_seq_.try_emplace(f.media_ssrc, f.seq);
    if (first || it->second != f.seq) ++n;
    it->second = f.seq;
  }
  return n;
}

std::vector<std::uint8_t> RtcpFeedback::empty_report(std::uint32_t ssrc, const std::string& cname) {
  std::vector<std::uint8_t> out;
  put_header(out, 0, kReceiverReport, 2);
  put32(out, ssrc);
  // SDES: one chunk (SSRC, CNAME item, end), padded with zero bytes to a 32-bit boundary.
  const std::size_t name = std::min<std::size_t>(cname.size(), 255);
  const std::size_t chunk = 4 + 2 + name + 1;
  const std::size_t words = 1 + (chunk + 3) / 4;
  put_header(out, 1, kSourceDescription, words);
  put32(out, ssrc);
  out.push_back(1);  // CNAME
  out.push_back(static_cast<std::uint8_t>(name));
  out.insert(out.end(), cname.begin(), cname.begin() + static_cast<std::ptrdiff_t>(name));
  while (out.size() < 8 + words * 4) out.push_back(0);
  return out;
}

std::vector<std::uint8_t> RtcpFeedback::pli(std::uint32_t sender_ssrc, std::uint32_t media_ssrc) {
  std::vector<std::uint8_t> out;
  put_header(out, kFmtPli, kPayloadSpecificFeedback, 3);
  put32(out, sender_ssrc);
  put32(out, media_ssrc);
  return out;
}

std::vector<std::uint8_t> RtcpFeedback::fir(std::uint32_t sender_ssrc, std::uint32_t media_ssrc,
                                            std::uint8_t seq) {
  std::vector<std::uint8_t> out;
  put_header(out, kFmtFir, kPayloadSpecificFeedback, 5);
  put32(out, sender_ssrc);
  put32(out, 0);
  put32(out, media_ssrc);
  out.push_back(seq);
  out.insert(out.end(), 3, 0);
  return out;
}

}  // namespace scorpion::vehicle::media
