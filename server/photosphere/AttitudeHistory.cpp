#include "server/photosphere/AttitudeHistory.hpp"

#include <algorithm>

#include <Eigen/Geometry>

namespace scorpion::server::photosphere {

void AttitudeHistory::add(const Sample& s) {
  if (!samples_.empty() && s.t_mono_ns <= samples_.back().t_mono_ns) return;
  samples_.push_back(s);
  while (samples_.size() > 2 && samples_.front().t_mono_ns < s.t_mono_ns - keep_ns_) {
    samples_.pop_front();
  }
}

std::optional<AttitudeHistory::Sample> AttitudeHistory::at(std::int64_t t) const {
  if (samples_.empty() || t < samples_.front().t_mono_ns || t > samples_.back().t_mono_ns) {
    return std::nullopt;
  }
  const auto after =
      std::lower_bound(samples_.begin(), samples_.end(), t,
                       [](const Sample& s, std::int64_t x) { return s.t_mono_ns < x; });
  if (after->t_mono_ns == t || after == samples_.begin()) return *after;
  const Sample& b = *after;
  const Sample& a = *(after - 1);
  const double u =
      static_cast<double>(t - a.t_mono_ns) / static_cast<double>(b.t_mono_ns - a.t_mono_ns);
  const Eigen::Quaterniond qa(a.attitude_wxyz[0], a.attitude_wxyz[1], a.attitude_wxyz[2],
                              a.attitude_wxyz[3]);
  const Eigen::Quaterniond qb(b.attitude_wxyz[0], b.attitude_wxyz[1], b.attitude_wxyz[2],
                              b.attitude_wxyz[3]);
  const Eigen::Quaterniond q = qa.normalized().slerp(u, qb.normalized());
  Sample out;
  out.t_mono_ns = t;
  out.attitude_wxyz = {q.w(), q.x(), q.y(), q.z()};
  for (int i = 0; i < 3; ++i) {
    out.position_ned[i] = a.position_ned[i] + u * (b.position_ned[i] - a.position_ned[i]);
  }
  return out;
}

}  // namespace scorpion::server::photosphere
