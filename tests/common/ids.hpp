#pragma once
// Result records name objects by id beside their indices (core/types.hpp): the
// ids must be those of the scene's objects at those indices, in the same order.
#include <unpile/io/scene_io.hpp>
#include <unpile/scene/scene.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace unpile::test {

inline void expectIds(const Scene& scene, const std::vector<int>& indices, const std::vector<std::string>& ids) {
  ASSERT_EQ(ids.size(), indices.size());
  for (size_t k = 0; k < indices.size(); ++k) EXPECT_EQ(ids[k], scene.objects.at(indices[k]).id) << "entry " << k;
}

inline void expectId(const Scene& scene, int index, const std::string& id) {
  EXPECT_EQ(id, scene.objects.at(index).id) << "index " << index;
}

// Every scene of tests/data/analysis, read (the hand-derived analysis cases).
inline std::vector<SceneDocument> analysisScenes() {
  std::vector<SceneDocument> scenes;
  for (const auto& file : std::filesystem::directory_iterator(std::string(UNPILE_TEST_DATA) + "/analysis"))
    if (file.path().extension() == ".json") scenes.push_back(readScene(file.path().string()));
  return scenes;
}

}  // namespace unpile::test
