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

std::vector<int> Scene::movableObjects() const {
  std::vector<int> movable;
  for (int i = 0; i < static_cast<int>(objects.size()); ++i)
    if (!objects[i].is_static) movable.push_back(i);
  return movable;
}

std::vector<std::string> Scene::idsOf(const std::vector<int>& indices) const {
  std::vector<std::string> ids;
  ids.reserve(indices.size());
  for (int i : indices) ids.push_back(objects[i].id);
  return ids;
}

}  // namespace unpile
