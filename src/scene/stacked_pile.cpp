#include <unpile/core/random.hpp>
#include <unpile/scene/container.hpp>
#include <unpile/scene/stacked_pile.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace unpile {
namespace {

enum class Piece { kBox, kUpright, kBarrel, kLying };

// "B12" and the like (appending, not "B" + string: GCC 12 warns falsely on that).
std::string label(char prefix, int number) {
  std::string id(1, prefix);
  id += std::to_string(number);
  return id;
}

}  // namespace

Scene stackedBoxPile(const StackedPileOptions& o) {
  Scene scene;
  scene.objects = iso20Container(Vec3::Zero(), 0.5);
  Random rng(o.seed);  // integers are taken modulo n from its raw bits, as the bundled piles were made

  // The next piece of a column (no draw at all for boxes: their piles stay as they were).
  auto nextPiece = [&](bool lying_below) {
    if (lying_below) return Piece::kLying;
    switch (o.kind) {
      case PileKind::kBox: return Piece::kBox;
      case PileKind::kBarrel: return Piece::kBarrel;
      case PileKind::kCylinder: return rng.uniform(0, 1) < o.lying_fraction ? Piece::kLying : Piece::kUpright;
      case PileKind::kMix: {
        const Piece round = rng.uniform(0, 1) < o.lying_fraction ? Piece::kLying : Piece::kUpright;
        const Piece pieces[] = {Piece::kBox, round, Piece::kBarrel};
        return pieces[rng.bits() % 3];
      }
    }
    return Piece::kBox;
  };

  // Columns fill the floor from the back wall to the door; once every cell has
  // one, further columns go on top of the existing ones, cycling in the same
  // order, so a large pile grows upwards instead of spilling out of the door.
  // Piles that fit on the floor are unchanged by this.
  const int columns_across = static_cast<int>(Iso20::kWidth / o.cell);
  const int cells = columns_across * static_cast<int>(Iso20::kLength / o.cell);
  struct ColumnTop {
    double z = 0.0;
    bool lying_below = false;
  };
  std::vector<ColumnTop> tops(cells);
  int placed = 0;
  int placed_at_cycle_start = 0;
  for (int column = 0; placed < o.boxes; ++column) {
    if (column % cells == 0 && column > 0) {
      if (placed == placed_at_cycle_start)
        throw std::invalid_argument("stackedBoxPile: " + std::to_string(o.boxes) +
                                    " objects do not fit under the container ceiling");
      placed_at_cycle_start = placed;
    }
    const int cell = column % cells;
    const int row = cell / columns_across, across = cell % columns_across;
    const double x = Iso20::kLength - o.cell * (row + 0.5);
    const double y = (across - 0.5 * (columns_across - 1)) * o.cell;
    const int height = 1 + static_cast<int>(rng.bits() % o.max_per_column);
    double& z = tops[cell].z;
    bool& lying_below = tops[cell].lying_below;
    for (int level = 0; level < height && placed < o.boxes; ++level) {
      const Piece piece = nextPiece(lying_below);
      SceneObject object;
      if (piece == Piece::kBox) {
        // Drawn z, y, x: the order in which GCC evaluated the constructor's
        // arguments when these piles were made, fixed here for every compiler.
        const double height_z = rng.uniform(o.min_height, o.max_height);
        const double side_y = rng.uniform(o.min_side, o.max_side);
        const double side_x = rng.uniform(o.min_side, o.max_side);
        const Vec3 size(side_x, side_y, height_z);
        if (z + size.z() > Iso20::kHeight) break;
        object.id = label('B', ++placed);
        object.shape = Shape(ConvexPolyhedron::box(size));
        // The offsets drawn y first, as GCC did when these piles were made.
        const double jitter_y = rng.uniform(-o.jitter, o.jitter);
        const double jitter_x = rng.uniform(-o.jitter, o.jitter);
        object.X_WO.translation() = Vec3(x + jitter_x, y + jitter_y, z + 0.5 * size.z());
        z += size.z();
      } else if (piece == Piece::kLying) {
        // Axis along y; turned half a segment about it so that a facet is at the bottom
        // (and, for a multiple of 4 segments, at the top).
        const double radius = 0.5 * rng.uniform(o.min_height, o.max_height);
        const double length = rng.uniform(o.min_side, o.max_side);
        const double half_height = radius * std::cos(std::numbers::pi / o.segments);
        if (z + 2 * half_height > Iso20::kHeight) break;
        object.id = label('C', ++placed);
        object.shape = Shape(ConvexPolyhedron::cylinder(radius, length, o.segments));
        object.X_WO.linear() = (Eigen::AngleAxisd(-0.5 * std::numbers::pi, Vec3::UnitX()) *
                                Eigen::AngleAxisd(std::numbers::pi / o.segments, Vec3::UnitZ()))
                                   .toRotationMatrix();
        object.X_WO.translation() = Vec3(x, y + rng.uniform(-o.jitter, o.jitter), z + half_height);
        z += 2 * half_height;
        lying_below = true;
      } else {
        const bool barrel = piece == Piece::kBarrel;
        const double widest = 0.5 * rng.uniform(o.min_side, o.max_side);
        const double h = rng.uniform(o.min_height, o.max_height);
        if (z + h > Iso20::kHeight) break;
        object.id = label(barrel ? 'R' : 'C', ++placed);
        object.shape = Shape(barrel ? ConvexPolyhedron::barrel(widest / o.barrel_bulge, widest, h, o.segments)
                                    : ConvexPolyhedron::cylinder(widest, h, o.segments));
        const double dx = rng.uniform(-o.jitter, o.jitter);
        const double dy = rng.uniform(-o.jitter, o.jitter);
        object.X_WO.translation() = Vec3(x + dx, y + dy, z + 0.5 * h);
        z += h;
      }
      object.mass_min = o.mass_min;
      object.mass_max = o.mass_max;
      scene.objects.push_back(std::move(object));
    }
  }
  return scene;
}

}  // namespace unpile
