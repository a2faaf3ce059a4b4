// unpile: which object can a robot take out of a pile without moving the others.
// Exit status: 0 done, 2 bad input (one line on stderr), 1 any other failure.
#include "commands.hpp"

#include <unpile/core/error.hpp>
#include <unpile/statics/equilibrium.hpp>

#include <iostream>
#include <map>
#include <string>

namespace unpile::cli {

SceneDocument loadScene(const std::string& path) {
  SceneDocument doc = readScene(path);
  for (const std::string& warning : doc.warnings) std::cerr << "warning: " << warning << "\n";
  return doc;
}

}  // namespace unpile::cli

int main(int argc, char** argv) {
  unpile::retainLpWorkspace();  // analyze, plan, run and agree solve thousands of small LPs
  CLI::App app{"unpile: safe object extraction from piles (Mojtahedzadeh 2016)", "unpile"};
  app.set_version_flag("--version", std::string("unpile ") + UNPILE_VERSION);
  app.require_subcommand(1);
  std::map<CLI::App*, unpile::cli::Action> actions;
  auto add = [&](const char* name, const char* help, auto registrar) {
    CLI::App* sub = app.add_subcommand(name, help);
    actions[sub] = registrar(*sub);
  };
  add("analyze", "contacts, ACT and SUPP relations, cost of removing each object, safest objects",
      unpile::cli::addAnalyze);
  add("plan", "a whole unloading sequence: remove the safest object, analyse again, repeat", unpile::cli::addPlan);
  add("run", "the whole chain on detected objects: refine, analyze, plan, with a summary", unpile::cli::addRun);
  add("validate", "check a scene; list inter-penetrating pairs with their depth", unpile::cli::addValidate);
  add("refine", "resolve inter-penetrations by the smallest translations", unpile::cli::addRefine);
  add("perturb", "add Gaussian pose noise to the movable objects", unpile::cli::addPerturb);
  add("compare", "pose errors IPE, RPE and PER of a refined scene against the truth", unpile::cli::addCompare);
  add("generate", "a random pile settled by physics (Bullet) in a 20-foot container, on a floor or a pallet; "
      "many piles with --count", unpile::cli::addGenerate);
  add("oracle", "removal ground truth by simulation: what moves when each object is taken out",
      unpile::cli::addOracle);
  add("agree", "agreement of analyze (local and cascade) with the oracle on piles: confusion matrices, disagreements",
      unpile::cli::addAgree);
  add("scan", "simulated range scan (kinect, sr4000, fotonic-b70, lms200-tilt, ideal, custom): point cloud, "
      "visible fraction of each object", unpile::cli::addScan);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "unpile: " << e.what() << " (see unpile --help)\n";
    return 2;
  }
  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
  } catch (const unpile::InputError& e) {
    std::string line = e.what();  // one line, whatever the ids and file names hold
    for (char& c : line)
      if (c == '\n' || c == '\r') c = ' ';
    std::cerr << line << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "unpile: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
