#include "vehicle/sim/CurrentModel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace scorpion::vehicle::sim {

void CurrentConfig::validate() const {
  auto check = [](bool ok, const std::string& field, double v, const std::string& allowed) {
    if (!ok) {
      throw std::invalid_argument("current: " + field + " = " + std::to_string(v) +
                                  " is not allowed (" + allowed + ")");
    }
  };
  for (int i = 0; i < 3; ++i) {
    check(std::isfinite(steady_ned[i]) && std::abs(steady_ned[i]) <= 3,
          "steady_ned[" + std::to_string(i) + "]", steady_ned[i], "-3 to 3 m/s");
  }
  check(std::isfinite(gust_sigma_m_s) && gust_sigma_m_s >= 0 && gust_sigma_m_s <= 1,
        "gust_sigma_m_s", gust_sigma_m_s, "0 to 1 m/s");
  check(std::isfinite(gust_time_s) && gust_time_s >= 0.1 && gust_time_s <= 3600, "gust_time_s",
        gust_time_s, "0.1 to 3600 s");
  check(std::isfinite(gust_clip_m_s) && gust_clip_m_s >= 0 && gust_clip_m_s <= 1, "gust_clip_m_s",
        gust_clip_m_s, "0 to 1 m/s");
}

CurrentModel::CurrentModel(const CurrentConfig& config) : config_(config), rng_(config.seed) {
  config_.validate();
  // Start from the stationary distribution, as the sea would have been before we arrived.
  for (int i = 0; i < 2; ++i) {
    gust_[i] = std::clamp(config_.gust_sigma_m_s * normal_(rng_), -config_.gust_clip_m_s,
                          config_.gust_clip_m_s);
  }
}

void CurrentModel::set_gusts(double sigma_m_s, double time_s, double clip_m_s) {
  CurrentConfig c = config_;
  c.gust_sigma_m_s = sigma_m_s;
  c.gust_time_s = time_s;
  c.gust_clip_m_s = clip_m_s;
  c.validate();
  config_ = c;
  last_dt_ = -1;
  for (int i = 0; i < 2; ++i) gust_[i] = std::clamp(gust_[i], -clip_m_s, clip_m_s);
}

void CurrentModel::step(double dt) {
  if (config_.gust_sigma_m_s <= 0 || dt <= 0) {
    if (config_.gust_sigma_m_s <= 0) gust_.setZero();
    return;
  }
  if (dt != last_dt_) {
    last_dt_ = dt;
    a_ = std::exp(-dt / config_.gust_time_s);
    s_ = config_.gust_sigma_m_s * std::sqrt(1 - a_ * a_);
  }
  for (int i = 0; i < 2; ++i) {
    gust_[i] = std::clamp(a_ * gust_[i] + s_ * normal_(rng_), -config_.gust_clip_m_s,
                          config_.gust_clip_m_s);
  }
}

Eigen::Vector3d CurrentModel::current_ned() const {
  return config_.steady_ned + Eigen::Vector3d(gust_.x(), gust_.y(), 0);
}

}  // namespace scorpion::vehicle::sim
