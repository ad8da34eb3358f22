#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace scorpion::server::recording {

// The part of a file one GET asks for, from its Range header (RFC 9110 section 14): a single
// "bytes=first-last", "bytes=first-" or "bytes=-suffix" range, clamped to the file's size now.
// Anything else (no header, another unit, several ranges, bad syntax) means the whole file, as
// the RFC lets a server ignore a Range it does not serve; a range that starts past the end is
// unsatisfiable (416). Pure: no I/O.
class ByteRange {
 public:
  enum class Kind { kWhole, kPartial, kUnsatisfiable };

  static ByteRange parse(std::string_view header, std::uint64_t size);

  [[nodiscard]] Kind kind() const { return kind_; }
  [[nodiscard]] std::uint64_t first() const { return first_; }
  // Bytes to send (0 for an unsatisfiable range).
  [[nodiscard]] std::uint64_t length() const { return length_; }
  // The Content-Range value: "bytes 0-99/1234" for a part, "bytes */1234" when unsatisfiable.
  [[nodiscard]] std::string content_range() const;

 private:
  ByteRange(Kind kind, std::uint64_t first, std::uint64_t length, std::uint64_t size)
      : kind_(kind), first_(first), length_(length), size_(size) {}

  Kind kind_;
  std::uint64_t first_;
  std::uint64_t length_;
  std::uint64_t size_;
};

}  // namespace scorpion::server::recording
