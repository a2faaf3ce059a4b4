// Fuzz harness: the whole analysis (contacts, ACT, the equilibrium LPs, the
// removal analysis) on tiny scenes: a floor and one to three boxes of random
// sizes, poses and masses near it and each other. Whatever the scene, the
// report is well formed: supports name movable objects other than their own,
// and the solver never aborts (CLP failures are counted, not fatal).
#include <unpile/decision/decision.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace unpile;
  fuzz::FuzzInput in(data, size);
  Scene scene;
  SceneObject floor;
  floor.id = "floor";
  floor.shape = Shape(ConvexPolyhedron::box({4, 4, 0.1}));
  floor.X_WO.translation() = Vec3(0, 0, -0.05);
  floor.is_static = true;
  scene.objects.push_back(floor);
  const int boxes = 1 + in.byte() % 3;
  for (int i = 0; i < boxes; ++i) {
    SceneObject o;
    o.id = "b" + std::to_string(i);
    // Each number read in its own statement: argument order is the compiler's choice.
    const double x = in.logUniform(0.01, 1.0), y = in.logUniform(0.01, 1.0);
    const Vec3 size(x, y, in.logUniform(0.01, 1.0));
    o.shape = Shape(ConvexPolyhedron::box(size));
    o.X_WO.linear() = in.orientation().toRotationMatrix();
    const double px = in.symmetric(0.5), py = in.symmetric(0.5);
    o.X_WO.translation() = Vec3(px, py, 0.5 + in.symmetric(0.5));
    o.mass_min = in.logUniform(1e-3, 1e5);
    o.mass_max = o.mass_min * in.logUniform(1.0, 10.0);
    o.friction = in.byte() / 255.0 * 2.0;
    scene.objects.push_back(o);
  }
  const SceneAnalysis a = analyzeScene(scene);
  FUZZ_CHECK(a.decision.objects.size() == static_cast<size_t>(boxes));
  for (const ObjectDecision& o : a.decision.objects)
    for (int s : o.supports) FUZZ_CHECK(s != o.object && s > 0 && s <= boxes);
  for (const Contact& c : a.contacts) FUZZ_CHECK(c.normal.allFinite() && c.points.size() > 0);
  return 0;
}
