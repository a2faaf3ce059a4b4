// Pair features and support probabilities of one detected set (thesis §5.3.2):
// a 5-object set and a cloud of 300k points, the size of a full Kinect frame
// (issue 10: features <= 50 ms). docs/benchmarks.md.
#include <unpile/core/random.hpp>
#include <unpile/learning/support_model.hpp>

#include <benchmark/benchmark.h>

namespace {

using namespace unpile;

Scene fiveBoxes() {
  Scene scene;
  SceneObject floor;
  floor.id = "floor";
  floor.shape = Shape(ConvexPolyhedron::box(Vec3(4, 4, 0.2)));
  floor.X_WO.translation() = Vec3(0, 0, -0.1);
  floor.is_static = true;
  scene.objects.push_back(floor);
  for (int k = 0; k < 5; ++k) {
    SceneObject o;
    o.id = std::string("B").append(std::to_string(k));
    o.shape = Shape(ConvexPolyhedron::box(Vec3(0.4, 0.4, 0.4)));
    o.X_WO.translation() = Vec3(0.5 * (k % 3), 0.0, 0.2 + 0.4 * (k / 3));
    scene.objects.push_back(o);
  }
  return scene;
}

Vec3List cloud(int points) {
  Random random(1);
  Vec3List cloud;
  for (int k = 0; k < points; ++k)
    cloud.push_back(Vec3(random.uniform(-0.2, 1.2), random.uniform(-0.2, 0.2), random.uniform(0.0, 0.8)));
  return cloud;
}

void BM_SetFeatures(benchmark::State& state) {
  const Scene scene = fiveBoxes();
  const Vec3List points = cloud(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(detectedFeatures(scene, points, FeatureOptions{}));
}
BENCHMARK(BM_SetFeatures)->Arg(300000)->Unit(benchmark::kMillisecond);

void BM_PredictWithShippedModel(benchmark::State& state) {
  const Scene scene = fiveBoxes();
  const Vec3List points = cloud(static_cast<int>(state.range(0)));
  const SupportModel model = SupportModel::shippedDefault();
  for (auto _ : state) benchmark::DoNotOptimize(model.predict(scene, points));
}
BENCHMARK(BM_PredictWithShippedModel)->Arg(300000)->Unit(benchmark::kMillisecond);

}  // namespace
