#include "vehicle/calibration/BoardSpec.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace scorpion::vehicle::calibration {

std::optional<BoardSpec> BoardSpec::parse(const std::string& size, double square_m,
                                          std::string& error) {
  const auto x = size.find('x');
  BoardSpec b;
  const char* end = size.data() + size.size();
  auto whole = [](const char* first, const char* last, int& v) {
    const auto [ptr, ec] = std::from_chars(first, last, v);
    return first != last && ec == std::errc() && ptr == last;
  };
  if (x == std::string::npos || !whole(size.data(), size.data() + x, b.inner_cols) ||
      !whole(size.data() + x + 1, end, b.inner_rows)) {
    error = "board '" + size + "' must be COLSxROWS inner corners, e.g. 9x6";
    return std::nullopt;
  }
  if (b.inner_cols < 2 || b.inner_rows < 2 || b.inner_cols > 40 || b.inner_rows > 40) {
    error = "board '" + size + "' needs 2..40 inner corners each way";
    return std::nullopt;
  }
  if (b.inner_cols == b.inner_rows) {
    // A square pattern has no defined orientation: views would disagree on which corner is
    // first and the solve would fail.
    error = "board '" + size + "' must have different counts across and down (e.g. 9x6)";
    return std::nullopt;
  }
  if (!(std::isfinite(square_m) && square_m > 0.001 && square_m < 1)) {
    error = "square " + std::to_string(square_m) + " m must be within 0.001..1 m (metres)";
    return std::nullopt;
  }
  b.square_m = square_m;
  return b;
}

std::vector<cv::Point3f> BoardSpec::object_points() const {
  std::vector<cv::Point3f> p;
  p.reserve(static_cast<std::size_t>(inner_cols) * inner_rows);
  for (int r = 0; r < inner_rows; ++r) {
    for (int c = 0; c < inner_cols; ++c) {
      p.emplace_back(static_cast<float>(c * square_m), static_cast<float>(r * square_m), 0.0f);
    }
  }
  return p;
}

}  // namespace scorpion::vehicle::calibration
