#include <unpile/scene/container.hpp>
#include <unpile/scene/stacked_pile.hpp>

#include <random>

namespace unpile {

Scene stackedBoxPile(const StackedPileOptions& o) {
  Scene scene;
  scene.objects = iso20Container(Vec3::Zero(), 0.5);
  std::mt19937_64 rng(o.seed);
  // Uniform in [lo, hi) from the raw engine bits: identical on every platform.
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53; };

  const int columns_across = static_cast<int>(Iso20::kWidth / o.cell);
  int placed = 0;
  for (int column = 0; placed < o.boxes; ++column) {
    const int row = column / columns_across, across = column % columns_across;
    const double x = Iso20::kLength - o.cell * (row + 0.5);
    const double y = (across - 0.5 * (columns_across - 1)) * o.cell;
    const int height = 1 + static_cast<int>(rng() % o.max_per_column);
    double z = 0.0;
    for (int level = 0; level < height && placed < o.boxes; ++level) {
      const Vec3 size(uniform(o.min_side, o.max_side), uniform(o.min_side, o.max_side),
                      uniform(o.min_height, o.max_height));
      if (z + size.z() > Iso20::kHeight) break;
      SceneObject box;
      box.id = "B" + std::to_string(++placed);
      box.shape = Shape(ConvexPolyhedron::box(size));
      box.X_WO.translation() = Vec3(x + uniform(-0.03, 0.03), y + uniform(-0.03, 0.03), z + 0.5 * size.z());
      box.mass_min = o.mass_min;
      box.mass_max = o.mass_max;
      scene.objects.push_back(std::move(box));
      z += size.z();
    }
  }
  return scene;
}

}  // namespace unpile
