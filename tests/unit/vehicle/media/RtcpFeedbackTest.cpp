#include "vehicle/media/RtcpFeedback.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

using scorpion::vehicle::media::RtcpFeedback;

namespace {

std::vector<std::uint8_t> join(std::vector<std::uint8_t> a, const std::vector<std::uint8_t>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST(RtcpFeedback, ReadsAPliByteForByte) {
  // RFC 4585 6.1/6.3.1: V=2 FMT=1, PT=206, length 2, sender SSRC, media SSRC.
  const std::vector<std::uint8_t> pli = {0x81, 206, 0, 2, 0, 0, 0, 1, 0x12, 0x34, 0x56, 0x78};
  EXPECT_EQ(RtcpFeedback::pli(1, 0x12345678), pli);
  const auto p = RtcpFeedback::parse(pli);
  EXPECT_EQ(p.error, "");
  EXPECT_EQ(p.packets, 1);
  EXPECT_EQ(p.pli, 1);
  EXPECT_TRUE(p.firs.empty());
}

TEST(RtcpFeedback, ReadsEveryFirEntryWithItsSequenceNumber) {
  // RFC 5104 4.3.1: FMT=4, media SSRC 0, FCI entries of SSRC + seq + 3 reserved bytes.
  const std::vector<std::uint8_t> fir = {0x84, 206, 0, 6, 0, 0, 0, 1, 0, 0, 0,   0, 0, 0,
                                         0,    7,   3, 0, 0, 0, 0, 0, 0, 9, 200, 0, 0, 0};
  const auto p = RtcpFeedback::parse(fir);
  EXPECT_EQ(p.error, "");
  ASSERT_EQ(p.firs.size(), 2U);
  EXPECT_EQ(p.firs[0].media_ssrc, 7U);
  EXPECT_EQ(p.firs[0].seq, 3);
  EXPECT_EQ(p.firs[1].media_ssrc, 9U);
  EXPECT_EQ(p.firs[1].seq, 200);
  EXPECT_EQ(RtcpFeedback::parse(RtcpFeedback::fir(1, 7, 3)).firs.at(0).seq, 3);
}

TEST(RtcpFeedback, FindsTheFeedbackInsideACompoundPacket) {
  // As Janus sends it: a receiver report first, then the feedback.
  const auto datagram = join(join(RtcpFeedback::empty_report(5, "janus"), RtcpFeedback::pli(5, 6)),
                             RtcpFeedback::fir(5, 6, 1));
  const auto p = RtcpFeedback::parse(datagram);
  EXPECT_EQ(p.error, "");
  EXPECT_EQ(p.packets, 4);  // RR, SDES, PLI, FIR
  EXPECT_EQ(p.pli, 1);
  EXPECT_EQ(p.firs.size(), 1U);
}

TEST(RtcpFeedback, OtherFeedbackIsNoKeyframeRequest) {
  // Generic NACK (PT=205 FMT=1) and REMB (PT=206 FMT=15) look alike but ask for no keyframe.
  const std::vector<std::uint8_t> nack = {0x81, 205, 0, 3, 0, 0, 0, 1, 0, 0, 0, 2, 0, 5, 0, 0};
  const std::vector<std::uint8_t> remb = {0x8f, 206, 0, 2, 0, 0, 0, 1, 0, 0, 0, 0};
  const auto p = RtcpFeedback::parse(join(nack, remb));
  EXPECT_EQ(p.error, "");
  EXPECT_EQ(p.packets, 2);
  EXPECT_EQ(p.pli, 0);
  EXPECT_TRUE(p.firs.empty());
}

TEST(RtcpFeedback, MalformedInputIsReportedAndWhatCameBeforeStillCounts) {
  auto datagram = RtcpFeedback::pli(1, 2);
  datagram.push_back(0x81);  // a header cut short
  auto p = RtcpFeedback::parse(datagram);
  EXPECT_EQ(p.pli, 1);
  EXPECT_NE(p.error.find("truncated"), std::string::npos) << p.error;

  // A length beyond the datagram.
  p = RtcpFeedback::parse(std::vector<std::uint8_t>{0x81, 206, 0, 9, 0, 0, 0, 1});
  EXPECT_EQ(p.pli, 0);
  EXPECT_NE(p.error.find("only 8 are left"), std::string::npos) << p.error;

  // Not version 2 (an RTP packet of version 0, say).
  p = RtcpFeedback::parse(std::vector<std::uint8_t>{0x01, 206, 0, 2, 0, 0, 0, 1, 0, 0, 0, 1});
  EXPECT_NE(p.error.find("version 0"), std::string::npos) << p.error;

  // A PLI too short to hold its two SSRCs.
  p = RtcpFeedback::parse(std::vector<std::uint8_t>{0x81, 206, 0, 1, 0, 0, 0, 1});
  EXPECT_EQ(p.pli, 0);
  EXPECT_NE(p.error.find("at least 12"), std::string::npos) << p.error;

  EXPECT_EQ(RtcpFeedback::parse({}).packets, 0);
}

TEST(RtcpFeedback, EveryPliIsARequestButARepeatedFirIsNot) {
  RtcpFeedback f;
  EXPECT_EQ(f.new_requests(RtcpFeedback::parse(RtcpFeedback::pli(1, 2))), 1);
  EXPECT_EQ(f.new_requests(RtcpFeedback::parse(RtcpFeedback::pli(1, 2))), 1);
  EXPECT_EQ(f.new_requests(RtcpFeedback::parse(RtcpFeedback::fir(1, 2, 10))), 1);
  EXPECT_EQ(f.new_requests(RtcpFeedback::parse(RtcpFeedback::fir(1, 2, 10))), 0);  // a repeat
  EXPECT_EQ(f.new_requests(RtcpFeedback::parse(RtcpFeedback::fir(1, 2, 11))), 1);
  EXPECT_EQ(f.new_requests(RtcpFeedback::parse(RtcpFeedback::fir(1, 3, 11))), 1);  // other SSRC
}

TEST(RtcpFeedback, TheEmptyReportIsAValidCompoundPacket) {
  const auto r = RtcpFeedback::empty_report(0xdeadbeef, "scorpiond");
  ASSERT_EQ(r.size() % 4, 0U);
  // RR: V=2 RC=0, PT=201, length 1, the SSRC.
  EXPECT_EQ(r[0], 0x80);
  EXPECT_EQ(r[1], 201);
  EXPECT_EQ(r[3], 1);
  EXPECT_EQ(r[4], 0xde);
  // SDES: SC=1, PT=202, then the chunk with CNAME (item 1) "scorpiond".
  EXPECT_EQ(r[8], 0x81);
  EXPECT_EQ(r[9], 202);
  EXPECT_EQ(r[16], 1);
  EXPECT_EQ(r[17], 9);
  EXPECT_EQ(std::string(r.begin() + 18, r.begin() + 27), "scorpiond");
  EXPECT_EQ(r[27], 0);  // the end of the item list
  const auto p = RtcpFeedback::parse(r);
  EXPECT_EQ(p.error, "");
  EXPECT_EQ(p.packets, 2);
}
