#pragma once

#include <gst/gst.h>

#include <opencv2/core/mat.hpp>

#include <functional>
#include <memory>
#include <mutex>

#include "vehicle/image/CameraIntrinsics.hpp"
#include "vehicle/image/FrameInfo.hpp"
#include "vehicle/media/CameraBranch.hpp"
#include "vehicle/media/TeeBranch.hpp"
#include "vehicle/media/capture/CameraPipeline.hpp"
#include "vehicle/media/capture/FrameRing.hpp"
#include "vehicle/media/capture/LatestFrame.hpp"

namespace scorpion::vehicle::media {

// Perception's branch of a camera: raw_tee ! queue leaky (one buffer) ! appsink. Each raw frame
// goes to the consumer as a CV_8UC1 I420 image (height * 3 / 2 rows; cv::cvtColor(i420, bgr,
// cv::COLOR_YUV2BGR_I420) for BGR) with its identity and the camera's intrinsics, on this
// branch's own streaming thread: while the consumer is busy the newer frames replace the
// waiting one, and the camera and its other branches never wait. The Mat is shared with the
// branch's ring of recent frames (ring()): the consumer may keep it but never writes into it.
class FrameBranch : public CameraBranch {
 public:
  using Consumer = std::function<void(const image::FrameInfo&, const cv::Mat& i420,
                                      const image::CameraIntrinsics&)>;

  // Attaches to the (possibly playing) camera, which outlives the branch.
  explicit FrameBranch(capture::CameraPipeline& camera);
  ~FrameBranch() override = default;

  // Any thread, at any time; an empty function removes the consumer. Returns only once a call
  // already in progress has finished, so what the old consumer refers to may go right after.
  void set_consumer(Consumer c);
  // The newest raw frame (vision hooks).
  [[nodiscard]] const capture::LatestFrame& latest() const { return latest_; }
  // The last few seconds of frames by seq (measuring on a frozen picture).
  // Any thread (the ring locks itself).
  [[nodiscard]] capture::FrameRing& ring() { return ring_; }
  [[nodiscard]] const capture::FrameRing& ring() const { return ring_; }

 private:
  static GstFlowReturn on_sample(GstElement* sink, gpointer self);

  capture::CameraPipeline& camera_;
  std::mutex mu_;
  Consumer consumer_;  // called under mu_ (it only hands the frame over)
  capture::LatestFrame latest_;
  capture::FrameRing ring_;
  std::unique_ptr<TeeBranch> branch_;  // queue, appsink
};

}  // namespace scorpion::vehicle::media
