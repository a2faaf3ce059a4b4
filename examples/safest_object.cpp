// The library in a few lines: read a scene, make it consistent, and ask which
// object a robot can take out first without moving the others.
//
//   build/bin/safest_object examples/boxes20_detected.json
#include <unpile/core/error.hpp>
#include <unpile/decision/decision.hpp>
#include <unpile/io/scene_io.hpp>
#include <unpile/refine/refine.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: safest_object SCENE.json\n";
    return 2;
  }
  try {
    const unpile::SceneDocument doc = unpile::readScene(argv[1]);

    unpile::RefineOptions refine_options;
    refine_options.settle = true;  // detected objects float a little; let them rest
    const unpile::RefineResult refined = unpile::refine(doc.scene, refine_options);
    const unpile::Scene scene = unpile::applyTranslations(doc.scene, refined.translations);

    const unpile::SceneAnalysis analysis = unpile::analyzeScene(scene);
    for (const unpile::ObjectDecision& o : analysis.decision.objects)
      std::cout << o.id << ": supports " << o.cost << (o.safe() ? ", safe\n" : "\n");
    std::cout << "take first: " << analysis.decision.safest_ids.front() << "\n";
  } catch (const unpile::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
