#pragma once

#include <gst/gst.h>

#include <opencv2/core.hpp>

#include <atomic>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "vehicle/core/Clock.hpp"
#include "vehicle/sim/TruthPose.hpp"
#include "vehicle/sim/camera/GroundTruthLog.hpp"
#include "vehicle/sim/camera/SyntheticView.hpp"

namespace scorpion::vehicle::sim::camera {

// Feeds a synthetic camera's appsrc: renders the SyntheticView from the simulator's true pose
// at the configured rate on a thread of its own (never the control loop's), straight into the
// GstBuffer's memory. The objects in view go into the ground-truth log, keyed by the PTS.
class SyntheticFeed {
 public:
  using PoseSource = std::function<bool(sim::TruthPose&)>;

  SyntheticFeed(std::unique_ptr<SyntheticView> view, PoseSource pose, const core::Clock& clock,
                int fps);
  ~SyntheticFeed();
  SyntheticFeed(const SyntheticFeed&) = delete;
  SyntheticFeed& operator=(const SyntheticFeed&) = delete;

  void start(GstElement* appsrc);
  void stop();
  // Stops producing (the source "goes silent") without stopping the thread: for watchdog tests
  // and for a renderer that must pause.
  void set_paused(bool p) { paused_ = p; }
  // Keeps sending the last picture (a camera whose sensor hung): frames go on with new time
  // stamps, their content and ground truth no longer change.
  void set_frozen(bool f) { frozen_ = f; }
  [[nodiscard]] bool paused() const { return paused_; }
  [[nodiscard]] bool frozen() const { return frozen_; }
  [[nodiscard]] std::uint64_t frames_pushed() const { return pushed_; }
  // False while the view renders a stand-in (SyntheticView::showing_world). Any thread.
  [[nodiscard]] bool showing_world() const { return view_->showing_world(); }
  // Each pushed frame's objects in view, by PTS (for a truth detector and the overlays).
  [[nodiscard]] const std::shared_ptr<GroundTruthLog>& truth() const { return truth_; }

 private:
  void run();
  void push_one();

  std::unique_ptr<SyntheticView> view_;
  PoseSource pose_;
  const core::Clock& clock_;
  int fps_;
  GstElement* appsrc_ = nullptr;
  std::shared_ptr<GroundTruthLog> truth_ = std::make_shared<GroundTruthLog>();
  std::atomic<bool> running_{false};
  std::atomic<bool> paused_{false};
  std::atomic<bool> frozen_{false};
  cv::Mat last_;  // the last rendered picture (feed thread only), for a frozen camera
  std::atomic<std::uint64_t> pushed_{0};
  std::vector<GroundTruthObject> objects_;
  std::thread thread_;
};

}  // namespace scorpion::vehicle::sim::camera
