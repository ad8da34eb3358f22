#include "vehicle/media/capture/FrameSignature.hpp"

namespace scorpion::vehicle::media::capture {

FrameSignature FrameSignature::of(const image::I420View& frame) {
  // FNV-1a over the samples and the size (a resolution change is a change of picture).
  std::uint64_t h = 1469598103934665603ULL;
  const auto mix = [&h](std::uint64_t byte) {
    h ^= byte;
    h *= 1099511628211ULL;
  };
  mix(static_cast<std::uint64_t>(frame.width) & 0xffU);
  mix(static_cast<std::uint64_t>(frame.height) & 0xffU);
  if (frame.y == nullptr || frame.width <= 0 || frame.height <= 0) return {h, 0.0};
  std::int64_t diff_sum = 0, diff_n = 0;
  // Cell centres, so that the grid covers the picture evenly at any resolution.
  for (std::int64_t r = 0; r < kRows; ++r) {
    const std::int64_t y = (2 * r + 1) * frame.height / (2 * kRows);
    const std::uint8_t* row = frame.y + y * frame.stride_y;
    int prev = -1;
    for (std::int64_t c = 0; c < kCols; ++c) {
      const int v = row[(2 * c + 1) * frame.width / (2 * kCols)];
      mix(static_cast<std::uint64_t>(v));
      if (prev >= 0) {
        diff_sum += v > prev ? v - prev : prev - v;
        ++diff_n;
      }
      prev = v;
    }
  }
  return {h, static_cast<double>(diff_sum) / static_cast<double>(diff_n)};
}

}  // namespace scorpion::vehicle::media::capture
