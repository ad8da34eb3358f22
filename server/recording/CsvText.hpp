#pragma once

#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

namespace scorpion::server::recording {

// The CSV fields every log of ours writes the same way: numbers in fixed notation (locale-free,
// so a log parses anywhere), integers exact, text quoted only when it must be (RFC 4180).
class CsvText {
 public:
  static void number(std::string& out, double v, int decimals) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    out.append(buf, r.ptr);
  }

  template <typename Int>
  static void integer(std::string& out, Int v) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
  }

  // Quoted when it holds a comma, a quote or a line break; quotes doubled.
  static void field(std::string& out, std::string_view text) {
    if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
      out += text;
      return;
    }
    out += '"';
    for (const char c : text) {
      if (c == '"') out += '"';
      out += c;
    }
    out += '"';
  }
};

}  // namespace scorpion::server::recording
