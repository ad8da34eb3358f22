#include "vehicle/sim/render/PreparedScene.hpp"

#include <utility>

namespace scorpion::vehicle::sim::render {
namespace {
Scene validated(Scene s) {
  s.validate();
  return s;
}
}  // namespace

PreparedScene::PreparedScene(Scene scene) : PreparedScene(std::move(scene), nullptr) {}

PreparedScene::PreparedScene(Scene scene, std::shared_ptr<const SeabedTexture> seabed)
    : scene_(validated(std::move(scene))),
      water_(scene_.water),
      ranges_(water_),
      seabed_(seabed ? std::move(seabed)
                     : std::make_shared<const SeabedTexture>(scene_.seabed_seed)) {
  decals_.reserve(scene_.objects.size());
  for (const auto& object : scene_.objects) {
    if (const auto* m = std::get_if<Marker>(&object)) {
      decals_.emplace_back(DecalTexture::from_marker(*m));
    } else if (const auto* p = std::get_if<CrackedPanel>(&object)) {
      decals_.emplace_back(
          DecalTexture::from_panel(*p, scene_.seabed_seed * 1000 + static_cast<unsigned>(p->id)));
    } else if (const auto* c = std::get_if<Chessboard>(&object)) {
      decals_.emplace_back(DecalTexture::from_chessboard(*c));
    } else {
      decals_.emplace_back(std::nullopt);
    }
  }
}

std::shared_ptr<const PreparedScene> PreparedScene::with(Scene scene) const {
  if (scene.seabed_seed != scene_.seabed_seed) {
    return std::make_shared<const PreparedScene>(std::move(scene));
  }
  return std::make_shared<const PreparedScene>(std::move(scene), seabed_);
}

}  // namespace scorpion::vehicle::sim::render
