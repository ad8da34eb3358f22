#pragma once

namespace scorpion::proto {

// The wire protocol's version. The major part changes when a message changes
// incompatibly; clients send theirs in the hello and are refused on a major mismatch.
inline constexpr int kProtocolMajor = 1;
inline constexpr int kProtocolMinor = 0;
inline constexpr const char* kProtocolVersion = "1.0";

}  // namespace scorpion::proto
