#include <unpile/scene/scene.hpp>

#include <algorithm>

namespace unpile {

std::optional<int> Scene::find(const std::string& id) const {
  for (size_t i = 0; i < objects.size(); ++i)
    if (objects[i].id == id) return static_cast<int>(i);
  return std::nullopt;
}

int Scene::movableCount() const {
  return static_cast<int>(std::count_if(objects.begin(), objects.end(), [](const SceneObject& o) { return !o.is_static; }));
}

}  // namespace unpile
