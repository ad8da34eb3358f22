#include <gtest/gtest.h>

#include <filesystem>

#include "vehicle/perception/dnn/ShippedModel.hpp"
#include "vehicle/perception/dnn/YoloDetector.hpp"
#include "vehicle/perception/eval/DetectionEvaluator.hpp"
#include "vehicle/sim/dataset/SampleRenderer.hpp"
#include "vehicle/sim/dataset/SceneSampler.hpp"
#include "vehicle/sim/render/CameraMount.hpp"

// The detector Scorpion ships (data/models, trained by package-scripts/train-detector.sh) on a
// small set rendered here, with the held-out conditions of docs/benchmarks.md (a seed, seabed
// area, turbidity and light range the training never drew) but another seed than the benchmark.
using namespace scorpion::vehicle;
namespace dnn = perception::dnn;
namespace ds = sim::dataset;

namespace {

constexpr int kImages = 40;

ds::SamplerOptions held_out() {
  ds::SamplerOptions o;
  o.turbidity_min = 0.2;
  o.turbidity_max = 6.0;
  o.light_min = 0.45;
  o.light_max = 1.6;
  o.north_min_m = 30;
  o.north_max_m = 40.96;
  return o;
}

std::unique_ptr<dnn::YoloDetector> shipped(float score) {
  auto cfg = dnn::ShippedModel::config();
  cfg.score_threshold = score;
  std::string why;
  auto d = dnn::YoloDetector::load(cfg, why);
  EXPECT_TRUE(d) << why;
  return d;
}

}  // namespace

TEST(ShippedModel, LoadsAsUltralyticsWithTheObjectsClasses) {
  const auto d = shipped(0.25F);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->layout().layout, dnn::OutputLayout::kUltralytics);
  EXPECT_EQ(d->class_names(), ds::classes_of(ds::DatasetKind::kObjects));
  EXPECT_LT(std::filesystem::file_size(d->config().model), 10U << 20);  // under 10 MB
}

TEST(ShippedModel, FindsTheObjectsOfAHeldOutRenderedSet) {
  const auto d = shipped(0.01F);  // every candidate: AP ranks them all
  ASSERT_TRUE(d);
  const ds::SceneSampler sampler(ds::DatasetKind::kObjects, 424242, held_out());
  const ds::SampleRenderer renderer(ds::DatasetKind::kObjects);
  perception::eval::DetectionEvaluator evaluator(renderer.classes(), 0.25F);
  std::vector<image::Detection> dets;
  for (int i = 0; i < kImages; ++i) {
    const auto sample = renderer.render(sampler.sample(i));
    image::Frame frame;
    frame.bgr = sample.bgr;
    frame.camera = "front";
    frame.intrinsics = sim::render::front_camera_intrinsics(frame.bgr.cols, frame.bgr.rows);
    perception::eval::EvalImage image;
    for (const auto& o : sample.objects) {
      if (o.class_index >= 0) image.truth.push_back({o.cls, o.bbox_px, 1});
    }
    dets.clear();
    ASSERT_FALSE(d->detect(frame, dets)) << d->last_error();
    for (const auto& det : dets) image.detections.push_back({det.cls, det.bbox_px, det.score});
    evaluator.add(image);
  }
  const auto report = evaluator.report();
  // Measured on these 40 images with the shipped model (docs/benchmarks.md): mAP@0.5 0.224,
  // mAP@0.5:0.95 0.137. The margin absorbs OpenCV builds that round differently and still
  // fails a model that stopped seeing.
  constexpr double kMeasured50 = 0.224, kMeasured5095 = 0.137, kMargin = 0.05;
  EXPECT_GE(report.map50, kMeasured50 - kMargin);
  EXPECT_GE(report.map50_95, kMeasured5095 - kMargin / 2);
  for (const auto& c : report.classes) {
    std::printf("  %-10s truth %3d AP50 %.3f AP50:95 %.3f\n", c.cls.c_str(), c.truth, c.ap50,
                c.ap50_95);
  }
  std::printf("  mAP@0.5 %.3f mAP@0.5:0.95 %.3f\n", report.map50, report.map50_95);
}
