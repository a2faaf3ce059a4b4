#pragma once
// Physics-settled piles for the benchmarks, as `unpile generate --kind K
// --objects N --seed S` makes them, cached as scene files in a folder so that a
// pile is settled once per machine (a 100-object pile takes 10-60 s of Bullet).
#include <unpile/io/scene_io.hpp>
#include <unpile/simulation/generate.hpp>

#include <string>

namespace unpile::bench {

// The pile of GenerateOptions `options` (kind, objects, seed, box_side, ...),
// read from `folder` when it is there, else generated and written there.
SceneDocument settledPile(const GenerateOptions& options, const std::string& folder);

}  // namespace unpile::bench
