#include "vehicle/sim/render/WaterModel.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "vehicle/sim/render/RangeTable.hpp"
#include "vehicle/sim/render/Scene.hpp"

namespace scorpion::vehicle::sim::render {
namespace {

double distance(const Rgb3& a, const Rgb3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

TEST(WaterModel, IsTheAkkaynakTreibitzEquationPerChannel) {
  const WaterModel w(WaterParams{});
  const Rgb3 j{0.2, 0.5, 0.7}, b{0.1, 0.3, 0.05};
  const Rgb3 seen = w.observe(j, 4.0, b);
  for (int c = 0; c < 3; ++c) {
    const double expected =
        j[c] * std::exp(-w.beta_d()[c] * 4.0) + b[c] * (1 - std::exp(-w.beta_b()[c] * 4.0));
    EXPECT_NEAR(seen[c], expected, 1e-15);
    EXPECT_NE(w.beta_d()[c], w.beta_b()[c]) << "the revised model's two coefficients differ";
  }
  // At zero range the object is itself; at long range only the veiling light is left.
  EXPECT_NEAR(distance(w.observe(j, 0, b), j), 0, 1e-15);
  EXPECT_NEAR(distance(w.observe(j, 500, b), b), 0, 1e-12);
}

TEST(WaterModel, CoastalWaterLosesRedFirstAndLooksBlueGreen) {
  const WaterModel w(WaterParams{});
  EXPECT_GT(w.beta_d()[2], w.beta_d()[0]);  // red attenuates more than blue
  EXPECT_GT(w.beta_d()[0], w.beta_d()[1]);  // and blue more than green (coastal water)
  const Rgb3 veil = w.veiling_light(3);
  EXPECT_GT(veil[1], veil[2] * 2);
  EXPECT_GT(veil[0], veil[2] * 2);
  // Daylight fades with depth, red fastest.
  EXPECT_LT(w.ambient(5)[2] / w.ambient(0)[2], w.ambient(5)[1] / w.ambient(0)[1]);
  EXPECT_DOUBLE_EQ(w.ambient(-1)[1], w.ambient(0)[1]);
}

TEST(WaterModel, FarIsCloserToTheWaterAndTurbidityLowersContrast) {
  const WaterModel w(WaterParams{});
  const Rgb3 veil = w.veiling_light(3);
  const Rgb3 j{0.05, 0.05, 0.8};
  EXPECT_LT(distance(w.observe(j, 8, veil), veil), distance(w.observe(j, 2, veil), veil));

  WaterParams murky;
  murky.turbidity = 3;
  const WaterModel m(murky);
  auto contrast = [](const WaterModel& model) {
    const Rgb3 v = model.veiling_light(3);
    const Rgb3 bright = model.observe({0.8, 0.8, 0.8}, 3, v);
    const Rgb3 dark = model.observe({0.1, 0.1, 0.1}, 3, v);
    return (bright[1] - dark[1]) / (bright[1] + dark[1]);
  };
  EXPECT_LT(contrast(m), contrast(w));
  EXPECT_LT(m.range_for_transmission(0.05), w.range_for_transmission(0.05));
}

TEST(WaterModel, RangeTableMatchesTheModel) {
  const WaterModel w(WaterParams{});
  const RangeTable t(w);
  for (const double z : {0.0, 0.5, 3.2, 11.0}) {
    const int i = t.index(z);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(t.transmission(i)[c], std::exp(-w.beta_d()[c] * z), 2e-3);
      EXPECT_NEAR(t.backscatter(i)[c], 1 - std::exp(-w.beta_b()[c] * z), 2e-3);
    }
  }
  const int last = t.index(1e9);
  EXPECT_EQ(t.transmission(last)[1], 0.0f);
  EXPECT_EQ(t.backscatter(last)[1], 1.0f);
}

TEST(WaterModel, RejectsNonsenseNamingTheField) {
  WaterParams p;
  p.turbidity = -1;
  try {
    WaterModel w(p);
    FAIL() << "accepted a negative turbidity";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("turbidity"), std::string::npos) << e.what();
  }
  WaterParams clear;
  clear.absorption_per_m = {0, 0, 0};
  clear.turbidity = 0;
  EXPECT_THROW(WaterModel{clear}, std::invalid_argument);
}

TEST(Scene, DefaultSceneIsValidAndNamesEveryClass) {
  const Scene s = Scene::default_scene();
  EXPECT_NO_THROW(s.validate());
  EXPECT_DOUBLE_EQ(s.seabed_depth_m, 5.0);
  int markers = 0, pipes = 0, panels = 0, bottles = 0, jellyfish = 0;
  for (const auto& o : s.objects) {
    markers += std::holds_alternative<Marker>(o);
    pipes += std::holds_alternative<Pipe>(o);
    panels += std::holds_alternative<CrackedPanel>(o);
    bottles += std::holds_alternative<Bottle>(o);
    jellyfish += std::holds_alternative<Jellyfish>(o);
  }
  EXPECT_GE(markers, 3);
  EXPECT_EQ(pipes, 1);
  EXPECT_EQ(panels, 1);
  EXPECT_GE(bottles, 1);
  EXPECT_GE(jellyfish, 1);
}

TEST(Scene, KnownSizesAreTheMarkersPlatesAndLeaveOutClassesOfMixedSizes) {
  Scene s = Scene::default_scene();
  const auto sizes = s.known_sizes();
  EXPECT_EQ(sizes.at("marker_red_T"), 0.5);  // the T's plate
  EXPECT_EQ(sizes.at("marker_blue_square"), 0.3);
  EXPECT_EQ(sizes.at("marker_yellow_circle"), 0.3);
  EXPECT_EQ(sizes.count("bottle"), 0U);
  EXPECT_EQ(sizes.count("jellyfish"), 0U);
  EXPECT_EQ(s.classes().count("jellyfish"), 1U);
  Marker bigger = std::get<Marker>(s.objects[1]);
  bigger.id = 99;
  bigger.size_m = 0.6;
  s.objects.emplace_back(bigger);
  EXPECT_EQ(s.known_sizes().count(bigger.cls), 0U);
}

TEST(Scene, RejectsDuplicateIdsLongNamesAndFloatingJellyfish) {
  Scene s = Scene::default_scene();
  std::get<Marker>(s.objects[1]).id = std::get<Marker>(s.objects[0]).id;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = Scene::default_scene();
  std::get<Marker>(s.objects[0]).cls = "a_class_name_longer_than_23";
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = Scene::default_scene();
  for (auto& o : s.objects) {
    if (auto* j = std::get_if<Jellyfish>(&o)) j->centre_ned.z() = 9;  // below the seabed
  }
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace scorpion::vehicle::sim::render
