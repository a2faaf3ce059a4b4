#pragma once
// Physics-settled random piles (thesis §4.3.1, §5.5.1): N objects of one kind
// with uniformly drawn dimensions, masses and friction, dropped in layers into
// an ISO 20-foot container (or onto a floor, or a pallet) and settled with
// Bullet until every object is at rest.
//
// How a pile is made (generate.cpp):
//  1. All draws come first, object by object, from one std::mt19937_64 seeded
//     with the seed (our own transforms, random.hpp): the kind (mix: equal
//     shares, shuffled), the dimensions, mass, friction, and the orientation it
//     is dropped in (uniform on SO(3), or a random yaw with `upright`).
//  2. Batches: the objects not yet dropped are packed in rows over the drop
//     area, their bounding boxes apart by `drop_gap`, each just above the pile
//     under its footprint, so nothing starts inter-penetrating; the batch falls
//     until the pile is at rest (`batch_rest`) or for at most `batch_time`.
//     An object too tall for the room left under the ceiling is dropped lying
//     flat instead (its least-height axis vertical, same yaw).
//  3. In the container the door (x = 0) is closed by a temporary wall while
//     the pile is dropped and opened for the final settling, as when a loaded
//     container is opened; what falls out lands on the `ground` in front of it.
//  4. Final settling until `rest` holds, as displacement over the hold time (no
//     object moved more than 1 cm/s x 0.5 s = 5 mm or turned more than
//     3 deg/s x 0.5 s = 1.5 deg in the last 0.5 s by default; WindowRestMonitor),
//     or `settle_time` runs out: then the pile is
//     reported as not settled. Objects that fall off the world are dropped from
//     the scene and listed as lost.
// The written scene has the settled poses, each object's true mass and friction
// as single values and a "generation" object with every parameter, the seed and
// the settling statistics (including the deepest inter-penetration Bullet left,
// measured with unpile's exact SAT). Same options and seed, same bytes.
#include <unpile/scene/pile_kind.hpp>
#include <unpile/simulation/physics_world.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace unpile {

enum class PileBase { kIso20, kFloor, kPallet };
std::string toString(PileBase base);
PileBase pileBaseFromString(const std::string& name);  // throws std::invalid_argument

struct Interval {
  double min = 0.0, max = 0.0;
};

// A EUR pallet (EN 13698-1): 1.2 m x 0.8 m, 0.144 m high.
struct EuroPallet {
  static constexpr double kLength = 1.2, kWidth = 0.8, kHeight = 0.144;
};

// Limits that keep a run bounded in time and memory (docs/format.md, "Limits").
inline constexpr int kMaxPileObjects = 10000;
inline constexpr long kMaxDatasetSeeds = 1000000;  // seeds of one dataset run, per kind

struct GenerateOptions {
  PileKind kind = PileKind::kBox;
  int objects = 20;
  std::uint64_t seed = 1;
  PileBase base = PileBase::kIso20;
  bool upright = false;  // drop with a random yaw only (boxes square, cylinders standing)

  // Dimensions (m), uniformly drawn. Cartons: each side; cylinders and barrels:
  // radius (barrel: at its ends), height; a barrel's widest radius, at mid
  // height, is radius * bulge. The defaults let 100 objects of any kind fit
  // into the 20-foot container.
  Interval box_side{0.20, 0.55};
  Interval cylinder_radius{0.10, 0.25};
  Interval cylinder_height{0.25, 0.80};
  Interval barrel_radius{0.15, 0.25};
  Interval barrel_bulge{1.05, 1.20};
  Interval barrel_height{0.40, 0.80};
  int segments = 36;  // polygon edges of a circle (thesis §5.5.1)
  Interval mass{5.0, 40.0};     // kg
  Interval friction{0.4, 0.8};  // Coulomb coefficient of each object
  double base_friction = 0.5;   // floor, walls, pallet, ground

  // Damping only speeds up settling (a rest state does not depend on it); the
  // oracle simulates without.
  PhysicsOptions physics{.linear_damping = 0.1, .angular_damping = 0.3};
  RestThresholds rest;                         // the final criterion
  RestThresholds batch_rest{0.05, 15.0, 0.1};  // good enough to drop the next batch
  double drop_gap = 0.03;     // m, between dropped objects and above the pile
  double door_margin = 0.3;   // m, drop area starts this far inside the door
  double batch_time = 4.0;    // s, longest wait for one batch
  double settle_time = 30.0;  // s, longest final settling

  // Called now and then from the simulation loop: objects dropped so far, total, simulated time.
  std::function<void(int dropped, int total, double time)> progress;
};

// Throws std::invalid_argument naming the option when the options make no sense.
void validate(const GenerateOptions& options);

struct SettlingStats {
  bool settled = false;
  int batches = 0;
  long steps = 0;
  double simulated_time = 0.0;        // s
  double max_linear_speed = 0.0;      // m/s at the end
  double max_angular_speed_deg = 0.0; // deg/s at the end
  double max_penetration = 0.0;       // m, deepest pair (unpile's SAT) in the written scene
  int penetrating_pairs = 0;          // deeper than kOverlapTolerance
  std::vector<std::string> lost;      // fell off the world, not in the scene
};

struct GeneratedPile {
  nlohmann::json json;  // the scene file, with "generation"
  Scene scene;          // the same scene as read back from json
  SettlingStats stats;
};

GeneratedPile generatePile(const GenerateOptions& options);

// The "generation" record's parameters (no statistics), as written into piles
// and dataset indices.
nlohmann::json generationParameters(const GenerateOptions& options);

}  // namespace unpile
