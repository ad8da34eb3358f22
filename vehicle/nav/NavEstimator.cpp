#include "vehicle/nav/NavEstimator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace scorpion::vehicle::nav {

namespace {

double seconds(std::int64_t ns) {
  return static_cast<double>(ns) * 1e-9;
}

}  // namespace

void NavConfig::validate() const {
  auto check = [](bool ok, const char* field, double v, const char* allowed) {
    if (!ok) {
      throw std::invalid_argument(std::string("navigation: ") + field + " = " + std::to_string(v) +
                                  " is not allowed (" + allowed + ")");
    }
  };
  check(dvl_timeout_s > 0 && dvl_timeout_s <= 10, "dvl_timeout_s", dvl_timeout_s, "0 to 10 s");
  check(dvl_sigma_m_s >= 0 && dvl_sigma_m_s < 1, "dvl_sigma_m_s", dvl_sigma_m_s, "0 to 1 m/s");
  check(dvl_scale_sigma >= 0 && dvl_scale_sigma < 0.5, "dvl_scale_sigma", dvl_scale_sigma,
        "0 to 0.5");
  check(random_walk_m_per_sqrt_s >= 0 && random_walk_m_per_sqrt_s < 1, "random_walk_m_per_sqrt_s",
        random_walk_m_per_sqrt_s, "0 to 1");
  check(usbl_sigma_m > 0 && usbl_sigma_m < 100, "usbl_sigma_m", usbl_sigma_m, "0 to 100 m");
  check(usbl_gate > 0, "usbl_gate", usbl_gate, "> 0");
  check(usbl_reacquire_after >= 1, "usbl_reacquire_after", usbl_reacquire_after, ">= 1");
  check(visual_sigma_m_s >= 0 && visual_sigma_m_s < 1, "visual_sigma_m_s", visual_sigma_m_s,
        "0 to 1 m/s");
  check(visual_scale_sigma >= 0 && visual_scale_sigma < 0.5, "visual_scale_sigma",
        visual_scale_sigma, "0 to 0.5");
  check(visual_timeout_s > 0 && visual_timeout_s <= 10, "visual_timeout_s", visual_timeout_s,
        "0 to 10 s");
  check(visual_velocity_gain >= 0 && visual_velocity_gain <= 1, "visual_velocity_gain",
        visual_velocity_gain, "0 to 1");
  check(visual_current_gain >= 0 && visual_current_gain <= 1, "visual_current_gain",
        visual_current_gain, "0 to 1");
  check(max_sigma_m > 0, "max_sigma_m", max_sigma_m, "> 0 m");
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    check(model_mass_kg[k] > 0 && model_mass_kg[k] < 1000, "model_mass_kg", model_mass_kg[k],
          "0 to 1000 kg");
    check(model_linear_damping[k] >= 0 && model_linear_damping[k] < 1e4, "model_linear_damping",
          model_linear_damping[k], "0 to 10000 N s/m");
    check(model_quadratic_damping[k] >= 0 && model_quadratic_damping[k] < 1e4,
          "model_quadratic_damping", model_quadratic_damping[k], "0 to 10000 N s^2/m^2");
  }
  check(thruster_lag_s >= 0 && thruster_lag_s < 2, "thruster_lag_s", thruster_lag_s, "0 to 2 s");
  check(velocity_gain >= 0 && velocity_gain <= 1, "velocity_gain", velocity_gain, "0 to 1");
  check(correction_blend_s >= 0 && correction_blend_s <= 1, "correction_blend_s",
        correction_blend_s, "0 to 1 s");
  check(current_gain >= 0 && current_gain <= 1, "current_gain", current_gain, "0 to 1");
  check(depth_filter_hz > 0 && depth_filter_hz <= 20, "depth_filter_hz", depth_filter_hz,
        "0 to 20 Hz");
  check(depth_filter_damping > 0 && depth_filter_damping <= 2, "depth_filter_damping",
        depth_filter_damping, "0 to 2");
}

NavEstimator::NavEstimator(const NavConfig& cfg) : cfg_(cfg) {
  cfg_.validate();
  reset();
}

void NavEstimator::reset() {
  est_ = NavEstimate{};
  attitude_count_ = attitude_head_ = 0;
  anchor_count_ = anchor_head_ = 0;
  have_dvl_ = false;
  visual_source_ = false;
  dvl_t_ns_ = 0;
  have_visual_ = false;
  visual_t_ns_ = 0;
  visual_last_.setZero();
  anchor_.setZero();
  v_ne_.setZero();
  offset_.setZero();
  var_ = 0;  // the origin is the start point, by definition of the frame
  usbl_t_ns_ = 0;
  usbl_rejected_in_row_ = 0;
  velocity_count_ = velocity_head_ = 0;
  v_hat_.setZero();
  current_.setZero();
  force_lag_.setZero();
  blend_v_.setZero();
  blend_p_.setZero();
  last_p_.setZero();  // the raw dead-reckoned position of the last cycle
  have_last_p_ = false;
  have_depth_ = false;
  last_t_ns_ = 0;
  depth_ = depth_rate_ = 0;
}

Eigen::Quaterniond NavEstimator::attitude_at(std::int64_t t_ns) const {
  // The newest attitude taken at or before t_ns (the oldest one if t_ns is older still).
  const int cap = static_cast<int>(attitude_ring_.size());
  Eigen::Quaterniond best = Eigen::Quaterniond::Identity();
  for (int k = 1; k <= attitude_count_; ++k) {
    const auto& e = attitude_ring_[static_cast<std::size_t>((attitude_head_ - k + cap) % cap)];
    best = e.q;
    if (e.t_ns <= t_ns) break;
  }
  return best;
}

bool NavEstimator::raw_at(std::int64_t t_ns, Eigen::Vector2d& out) const {
  if (!have_dvl_) return false;
  if (t_ns >= dvl_t_ns_) {
    out = anchor_ + v_ne_ * std::min(seconds(t_ns - dvl_t_ns_), cfg_.dvl_timeout_s);
    return true;
  }
  const int cap = static_cast<int>(anchor_ring_.size());
  // Walk back from the newest anchor to the pair that brackets t_ns.
  for (int k = 1; k < anchor_count_; ++k) {
    const auto& newer = anchor_ring_[static_cast<std::size_t>((anchor_head_ - k + cap) % cap)];
    const auto& older = anchor_ring_[static_cast<std::size_t>((anchor_head_ - k - 1 + cap) % cap)];
    if (older.t_ns <= t_ns) {
      const double span = seconds(newer.t_ns - older.t_ns);
      const double w = span > 0 ? seconds(t_ns - older.t_ns) / span : 1.0;
      out = older.p + w * (newer.p - older.p);
      return true;
    }
  }
  return false;
}

void NavEstimator::on_dvl(const core::VehicleState& s) {
  const Eigen::Quaterniond q = attitude_at(s.dvl_t_mono_ns);
  const Eigen::Vector3d v_body(s.dvl_velocity_body[0], s.dvl_velocity_body[1],
                               s.dvl_velocity_body[2]);
  const Eigen::Vector3d v_ned = q * v_body;
  visual_source_ = false;
  dead_reckon(s.dvl_t_mono_ns, {v_ned.x(), v_ned.y()}, nullptr, cfg_.dvl_sigma_m_s,
              cfg_.dvl_scale_sigma, s.dvl_t_mono_ns, cfg_.velocity_gain, cfg_.current_gain);
}

void NavEstimator::on_visual(const core::VehicleState& s) {
  const Eigen::Vector2d p(s.visual_position_ne[0], s.visual_position_ne[1]);
  const std::int64_t t = s.visual_t_mono_ns;
  const bool first = !have_visual_;
  const Eigen::Vector2d step = p - visual_last_;
  const std::int64_t t_prev = visual_t_ns_;
  have_visual_ = true;
  visual_t_ns_ = t;
  visual_last_ = p;
  // With a DVL the camera is not needed; its positions are still followed, so that a DVL
  // dropping out hands over without a jump.
  if (s.dvl_valid && !visual_source_) return;
  visual_source_ = true;
  if (first || !have_dvl_) {
    // The first frame: the vehicle is where the estimate says; no velocity known yet.
    const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
    dead_reckon(t, zero, &zero, cfg_.visual_sigma_m_s, cfg_.visual_scale_sigma, t,
                cfg_.visual_velocity_gain, cfg_.visual_current_gain);
    return;
  }
  // A position difference is the mean velocity over the interval: it holds at its middle.
  const double dt = std::max(seconds(t - t_prev), 1e-3);
  dead_reckon(t, step / dt, &step, cfg_.visual_sigma_m_s, cfg_.visual_scale_sigma,
              t_prev + (t - t_prev) / 2, cfg_.visual_velocity_gain, cfg_.visual_current_gain);
}

void NavEstimator::dead_reckon(std::int64_t t_ns, const Eigen::Vector2d& v_new,
                               const Eigen::Vector2d* step_in, double sigma_m_s, double scale_sigma,
                               std::int64_t t_velocity_ns, double velocity_gain,
                               double current_gain) {
  const bool first = !have_dvl_;
  if (have_dvl_) {
    // A camera step spans any gap of untrusted frames whole (it is a position difference).
    const double gap = seconds(t_ns - dvl_t_ns_);
    const double dt = visual_source_ ? gap : std::min(gap, cfg_.dvl_timeout_s);
    // Trapezoid between the two measurements: the velocity changed smoothly in between.
    const Eigen::Vector2d step = step_in != nullptr ? *step_in : 0.5 * (v_ne_ + v_new) * dt;
    anchor_ += step;
    const double sv = sigma_m_s * dt;
    const double ss = scale_sigma * step.norm();
    var_ += sv * sv + ss * ss + cfg_.random_walk_m_per_sqrt_s * cfg_.random_walk_m_per_sqrt_s * dt;
  } else {
    // The first measurement: the vehicle is where the estimate says (the start point).
    have_dvl_ = true;
  }
  dvl_t_ns_ = t_ns;
  v_ne_ = v_new;
  if (first) {
    v_hat_ = v_new;
    current_ = v_new;  // drifting at first: the water carries it
    for (auto& e : velocity_ring_) e.p = v_new;
  }
  // The predictor's error at the measurement's own time corrects it now, and its history.
  Eigen::Vector2d predicted = v_hat_;
  const int vcap = static_cast<int>(velocity_ring_.size());
  for (int k = 1; k <= velocity_count_; ++k) {
    const auto& e = velocity_ring_[static_cast<std::size_t>((velocity_head_ - k + vcap) % vcap)];
    predicted = e.p;
    if (e.t_ns <= t_velocity_ns) break;
  }
  const Eigen::Vector2d innovation = v_new - predicted;
  const Eigen::Vector2d dv = velocity_gain * innovation;
  v_hat_ += dv;
  if (!first) blend_v_ += dv;
  for (auto& e : velocity_ring_) e.p += dv;
  current_ += current_gain * innovation;
  const int cap = static_cast<int>(anchor_ring_.size());
  anchor_ring_[static_cast<std::size_t>(anchor_head_)] = {dvl_t_ns_, anchor_};
  anchor_head_ = (anchor_head_ + 1) % cap;
  anchor_count_ = std::min(anchor_count_ + 1, cap);
}

void NavEstimator::on_usbl(const core::VehicleState& s) {
  usbl_t_ns_ = s.usbl_t_mono_ns;
  const Eigen::Vector2d fix(s.usbl_position_ned[0], s.usbl_position_ned[1]);
  Eigen::Vector2d raw;
  if (!have_dvl_) {
    // Without dead reckoning there is nothing to compare against: the fix is the estimate.
    anchor_.setZero();
    offset_ = fix;
    var_ = cfg_.usbl_sigma_m * cfg_.usbl_sigma_m;
    ++est_.usbl_accepted;
    return;
  }
  if (!raw_at(usbl_t_ns_, raw)) {
    ++est_.usbl_rejected;  // older than the history: too late to use
    return;
  }
  const Eigen::Vector2d innovation = fix - (raw + offset_);
  const double r = cfg_.usbl_sigma_m * cfg_.usbl_sigma_m;
  double s_var = var_ + r;
  if (innovation.squaredNorm() / s_var > cfg_.usbl_gate) {
    if (++usbl_rejected_in_row_ < cfg_.usbl_reacquire_after) {
      ++est_.usbl_rejected;
      return;
    }
    // Fixes keep disagreeing alike: the estimate has drifted, so trust it less.
    var_ = std::max(var_, 0.5 * innovation.squaredNorm());
    s_var = var_ + r;
  }
  usbl_rejected_in_row_ = 0;
  const double k = var_ / s_var;
  offset_ += k * innovation;
  blend_p_ += k * innovation;
  var_ *= 1 - k;
  ++est_.usbl_accepted;
}

void NavEstimator::predict_velocity(const Eigen::Vector2d& force_ne, double yaw, double dt) {
  if (dt <= 0) return;
  const double a = cfg_.thruster_lag_s > 0 ? 1 - std::exp(-dt / cfg_.thruster_lag_s) : 1.0;
  force_lag_ += a * (force_ne - force_lag_);
  // In the body frame, where the drag coefficients are.
  const Eigen::Rotation2Dd to_ned(yaw);
  const Eigen::Vector2d f = to_ned.inverse() * force_lag_;
  const Eigen::Vector2d vr = to_ned.inverse() * (v_hat_ - current_);
  Eigen::Vector2d acc;
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double drag = cfg_.model_linear_damping[k] * vr[i] +
                        cfg_.model_quadratic_damping[k] * std::abs(vr[i]) * vr[i];
    acc[i] = (f[i] - drag) / cfg_.model_mass_kg[k];
  }
  v_hat_ += to_ned * acc * dt;
}

void NavEstimator::update_depth(const core::VehicleState& s, double dt) {
  if (!have_depth_) {
    have_depth_ = true;
    depth_ = s.depth_m;
    depth_rate_ = 0;
    return;
  }
  // Second-order tracking filter (a continuous alpha-beta): the rate comes from the depth
  // sensor alone, so depth hold works with every sensor profile.
  const double w = 2 * std::numbers::pi * cfg_.depth_filter_hz;
  const double e = s.depth_m - depth_;
  depth_ += (depth_rate_ + 2 * cfg_.depth_filter_damping * w * e) * dt;
  depth_rate_ += w * w * e * dt;
}

const NavEstimate& NavEstimator::update(const core::VehicleState& s,
                                        const Eigen::Vector2d& force_ne) {
  const std::int64_t t = s.t_mono_ns;
  const double dt = last_t_ns_ == 0 ? 0.0 : std::clamp(seconds(t - last_t_ns_), 0.0, 0.1);
  last_t_ns_ = t;

  const int cap = static_cast<int>(attitude_ring_.size());
  attitude_ring_[static_cast<std::size_t>(attitude_head_)] = {
      t, Eigen::Quaterniond(s.attitude_wxyz[0], s.attitude_wxyz[1], s.attitude_wxyz[2],
                            s.attitude_wxyz[3])};
  attitude_head_ = (attitude_head_ + 1) % cap;
  attitude_count_ = std::min(attitude_count_ + 1, cap);

  if (have_dvl_) {
    const Eigen::Quaterniond q(s.attitude_wxyz[0], s.attitude_wxyz[1], s.attitude_wxyz[2],
                               s.attitude_wxyz[3]);
    const Eigen::Vector3d fwd = q * Eigen::Vector3d::UnitX();
    predict_velocity(force_ne, std::atan2(fwd.y(), fwd.x()), dt);
  }
  const int vcap = static_cast<int>(velocity_ring_.size());
  velocity_ring_[static_cast<std::size_t>(velocity_head_)] = {t, v_hat_};
  velocity_head_ = (velocity_head_ + 1) % vcap;
  velocity_count_ = std::min(velocity_count_ + 1, vcap);
  const Eigen::Vector2d v_before = v_ne_;
  const bool new_dvl = s.dvl_valid && (!have_dvl_ || s.dvl_t_mono_ns > dvl_t_ns_);
  if (new_dvl) on_dvl(s);
  const bool new_visual = s.visual_valid && (!have_visual_ || s.visual_t_mono_ns > visual_t_ns_);
  if (new_visual) on_visual(s);
  if (s.usbl_valid && s.usbl_t_mono_ns > usbl_t_ns_) on_usbl(s);
  update_depth(s, dt);

  // Blend the corrections of this cycle in: the jump of the raw estimate is held back and
  // released over correction_blend_s.
  const double keep = cfg_.correction_blend_s > 0 ? std::exp(-dt / cfg_.correction_blend_s) : 0;
  blend_v_ *= keep;
  blend_p_ *= keep;
  // The camera's source stays alive through a few untrusted frames (a fish, a cloud of silt),
  // up to its own timeout; the DVL's ends with its bottom lock.
  const bool dvl_alive =
      have_dvl_ && (visual_source_ ? seconds(t - dvl_t_ns_) <= cfg_.visual_timeout_s
                                   : s.dvl_valid && seconds(t - dvl_t_ns_) <= cfg_.dvl_timeout_s);
  Eigen::Vector2d raw = Eigen::Vector2d::Zero();
  if (have_dvl_ && !raw_at(t, raw)) raw = anchor_;
  // A DVL measurement re-anchors the extrapolation: blend that jump in too.
  if (have_last_p_ && (new_dvl || (new_visual && visual_source_)))
    blend_p_ += raw - (last_p_ + v_before * dt);
  last_p_ = raw;
  have_last_p_ = have_dvl_;
  const Eigen::Vector2d p = raw + offset_ - blend_p_;
  // Uncertainty keeps growing while the DVL is silent: extrapolation is a guess.
  const double silent = have_dvl_ ? seconds(t - dvl_t_ns_) : 0.0;
  const double sigma = std::sqrt(var_ + std::pow(cfg_.random_walk_m_per_sqrt_s, 2) * silent);

  est_.t_mono_ns = t;
  est_.position_ned = {p.x(), p.y(), depth_};
  est_.horizontal_sigma_m = sigma;
  est_.position_valid = dvl_alive && sigma <= cfg_.max_sigma_m;
  est_.velocity_valid = dvl_alive;
  const Eigen::Vector2d v_out = v_hat_ - blend_v_;
  est_.velocity_ned = {dvl_alive ? v_out.x() : 0.0, dvl_alive ? v_out.y() : 0.0, depth_rate_};
  est_.current_ne = {current_.x(), current_.y()};
  est_.depth_m = depth_;
  est_.depth_rate_m_s = depth_rate_;
  est_.dvl_age_ns = have_dvl_ ? t - dvl_t_ns_ : -1;
  return est_;
}

}  // namespace scorpion::vehicle::nav
