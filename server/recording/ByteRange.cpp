#include "server/recording/ByteRange.hpp"

#include <charconv>
#include <optional>

namespace scorpion::server::recording {

namespace {

// Digits only (no sign, no spaces), without overflow; nullopt otherwise.
std::optional<std::uint64_t> number(std::string_view s) {
  if (s.empty()) return std::nullopt;
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

ByteRange ByteRange::parse(std::string_view header, std::uint64_t size) {
  const ByteRange whole(Kind::kWhole, 0, size, size);
  const ByteRange unsatisfiable(Kind::kUnsatisfiable, 0, 0, size);
  header = trim(header);
  constexpr std::string_view kUnit = "bytes=";
  if (header.size() <= kUnit.size() || header.substr(0, kUnit.size()) != kUnit) return whole;
  const std::string_view spec = trim(header.substr(kUnit.size()));
  if (spec.find(',') != std::string_view::npos) return whole;  // several ranges: not served
  const auto dash = spec.find('-');
  if (dash == std::string_view::npos) return whole;
  const std::string_view a = trim(spec.substr(0, dash)), b = trim(spec.substr(dash + 1));
  if (a.empty()) {
    // The last n bytes; all of them when the file is shorter.
    const auto n = number(b);
    if (!n) return whole;
    if (*n == 0 || size == 0) return unsatisfiable;
    const std::uint64_t len = *n < size ? *n : size;
    return {Kind::kPartial, size - len, len, size};
  }
  const auto first = number(a);
  if (!first) return whole;
  std::uint64_t last = size == 0 ? 0 : size - 1;
  if (!b.empty()) {
    const auto l = number(b);
    if (!l || *l < *first) return whole;
    if (*l < last) last = *l;
  }
  if (*first >= size) return unsatisfiable;
  return {Kind::kPartial, *first, last - *first + 1, size};
}

std::string ByteRange::content_range() const {
  if (kind_ == Kind::kUnsatisfiable) return "bytes */" + std::to_string(size_);
  const std::uint64_t last = length_ == 0 ? first_ : first_ + length_ - 1;
  return "bytes " + std::to_string(first_) + "-" + std::to_string(last) + "/" +
         std::to_string(size_);
}

}  // namespace scorpion::server::recording
