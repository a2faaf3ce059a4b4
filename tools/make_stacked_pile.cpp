// Writes a deterministic stacked pile of boxes in an iso20 container as a scene
// file (the bundled examples are made with it; see examples/README.md).
#include <unpile/io/scene_io.hpp>
#include <unpile/scene/stacked_pile.hpp>

#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"make_stacked_pile: a deterministic pile of boxes in an iso20 container"};
  unpile::StackedPileOptions options;
  std::string out;
  app.add_option("--boxes", options.boxes, "number of boxes")->check(CLI::PositiveNumber);
  app.add_option("--seed", options.seed, "random seed");
  app.add_option("--out", out, "scene file to write (default stdout)");
  CLI11_PARSE(app, argc, argv);
  unpile::writeJson(unpile::newSceneJson(unpile::stackedBoxPile(options), true), out);
  return 0;
}
