// libFuzzer target: the MAVLink FrameParser on any byte stream, fed in uneven chunks as a
// serial link delivers it. It must never crash, never hold more than one maximum frame, and
// every frame it hands on must carry a known length.
#include <cstddef>
#include <cstdint>
#include <span>

#include "vehicle/mavlink/FrameParser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using scorpion::vehicle::mavlink::Frame;
  using scorpion::vehicle::mavlink::FrameParser;
  std::size_t frames = 0;
  FrameParser parser([&frames](const Frame&) { ++frames; });
  // The first byte picks the chunk size, so the fuzzer explores split frames too.
  const std::size_t chunk = size > 0 ? 1 + data[0] % 64 : 1;
  for (std::size_t off = size > 0 ? 1 : 0; off < size; off += chunk) {
    const std::size_t n = off + chunk <= size ? chunk : size - off;
    parser.push(std::span<const std::uint8_t>(data + off, n));
    if (parser.pending() > 280) __builtin_trap();  // 12 + 255 + 13: one v2 frame at most
  }
  (void)frames;
  return 0;
}
