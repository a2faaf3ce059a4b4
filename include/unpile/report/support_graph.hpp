#pragma once
// The support graph of an analysis as Graphviz DOT (thesis §5.2, as Fig. 5.11 right): one
// node per object coloured by its removal cost, SUPP edges solid (supporter ->
// supported, direct ones only: the rest is their transitive closure), ACT edges
// dashed (actor -> reactor); static objects only when they are in an edge. `dot -Tsvg` draws it.
#include <unpile/decision/decision.hpp>

#include <string>

namespace unpile {

// How an object is drawn in the support graph and the viewer.
enum class CostClass { kStatic, kCannotStand, kUndetermined, kDetermined };

// The fill colour of an object as "#rrggbb": cost 0 green, 1 yellow, 2 orange,
// 3 or more red; cannot stand as given purple, undetermined grey, static light grey.
std::string costColour(CostClass cls, int cost);

// The class of scene object `object` in `analysis`.
CostClass costClass(const Scene& scene, const SceneAnalysis& analysis, int object);

std::string supportGraphDot(const Scene& scene, const SceneAnalysis& analysis);

}  // namespace unpile
