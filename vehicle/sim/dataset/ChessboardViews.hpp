#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vehicle/image/CameraIntrinsics.hpp"
#include "vehicle/sim/TruthPose.hpp"
#include "vehicle/sim/render/PreparedScene.hpp"
#include "vehicle/sim/render/Scene.hpp"

namespace scorpion::vehicle::sim::dataset {

// One rendered calibration view: the image, the vehicle pose it was taken from and where the
// board's inner corners really are in it (projected through the true lens).
struct ChessboardView {
  cv::Mat bgr;
  sim::TruthPose pose;
  std::vector<cv::Point2f> corners_px;  // row by row, as findChessboardCorners orders them
};

// Seeded calibration sets from the renderer (`scorpion synth --kind chessboard`): a printed
// chessboard on the seabed in clear water, seen by one of the vehicle's cameras (through its
// true lens) from poses a diver would take: tilted up to 45 deg, turned about the optical
// axis, at distances where it spans a third to half the picture, its centre sent in turn to
// the picture's corners, edges and middle (where the lens distorts most and least), always
// whole.
class ChessboardViews {
 public:
  // camera: "front" or "wide" (throws std::invalid_argument otherwise).
  ChessboardViews(const std::string& camera, int width = 640, int height = 360,
                  render::Chessboard board = {});

  [[nodiscard]] const image::CameraIntrinsics& intrinsics() const { return k_; }
  [[nodiscard]] const render::Chessboard& board() const { return board_; }
  // `count` views from the seed; the same seed gives the same views.
  [[nodiscard]] std::vector<ChessboardView> render(int count, std::uint64_t seed) const;

 private:
  std::string camera_;
  image::CameraIntrinsics k_;
  render::Chessboard board_;
  std::shared_ptr<const render::PreparedScene> scene_;
};

}  // namespace scorpion::vehicle::sim::dataset
