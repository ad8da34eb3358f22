#include "vehicle/calibration/CalibrationFile.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "vehicle/image/LensPresets.hpp"

namespace scorpion::vehicle::calibration {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("scorpion-calib-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

TEST(CalibrationFile, RoundTripsThroughOpenCvYaml) {
  CalibrationResult r;
  r.intrinsics = image::CameraIntrinsics::from_fov(640, 360, 102,
                                                   image::LensPresets::pi_camera3_wide_flat_port());
  r.intrinsics.fy *= 1.001;
  r.rms_px = 0.12;
  const std::string path = temp_path("rt.yml");
  std::string error;
  ASSERT_TRUE(CalibrationFile::save(path, r, error)) << error;
  const auto k = CalibrationFile::load(path, error);
  ASSERT_TRUE(k.has_value()) << error;
  EXPECT_EQ(k->width, 640);
  EXPECT_DOUBLE_EQ(k->fx, r.intrinsics.fx);
  EXPECT_DOUBLE_EQ(k->fy, r.intrinsics.fy);
  EXPECT_EQ(k->distortion, r.intrinsics.distortion);
  std::filesystem::remove(path);
}

TEST(CalibrationFile, ABadFileNamesTheKey) {
  const std::string path = temp_path("bad.yml");
  std::ofstream(path) << "%YAML:1.0\n---\nimage_width: 640\nimage_height: 360\n";
  std::string error;
  EXPECT_FALSE(CalibrationFile::load(path, error).has_value());
  EXPECT_NE(error.find("camera_matrix"), std::string::npos) << error;
  std::ofstream(path) << "not yaml at all: [";
  EXPECT_FALSE(CalibrationFile::load(path, error).has_value());
  EXPECT_FALSE(CalibrationFile::load(temp_path("missing.yml"), error).has_value());
  EXPECT_NE(error.find("cannot read"), std::string::npos);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace scorpion::vehicle::calibration
