// unpile: which object can a robot take out of a pile without moving the others.
// Exit status: 0 done, 2 bad input (one line on stderr), 1 any other failure;
// a long run (generate --count, oracle, agree) stopped by SIGINT or SIGTERM: 128 + the signal (130, 143).
#include "command_suggestion.hpp"
#include "commands.hpp"

#include <unpile/core/error.hpp>
#include <unpile/statics/equilibrium.hpp>

#include <algorithm>
#include <iostream>
#include <map>
#include <string>
#include <vector>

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
  app.option_defaults()->always_capture_default();  // copied into each subcommand: --help shows every default
  std::map<CLI::App*, unpile::cli::Action> actions;
  std::vector<std::string> names;
  auto add = [&](const char* name, const char* help, auto registrar) {
    CLI::App* sub = app.add_subcommand(name, help);
    names.push_back(name);
    actions[sub] = registrar(*sub);
    for (CLI::Option* option : sub->get_options())
      if (option->get_default_str() == "[]") option->default_str("");  // an empty list is no default to show
  };
  add("analyze", "contacts, ACT and SUPP relations, cost of removing each object, safest objects",
      unpile::cli::addAnalyze);
  add("plan", "a whole unloading sequence: remove the safest object, analyse again, repeat", unpile::cli::addPlan);
  add("run", "the whole chain on detected objects: refine, analyze, plan, with a summary", unpile::cli::addRun);
  add("validate", "check a scene; list inter-penetrating pairs with their depth", unpile::cli::addValidate);
  add("refine", "resolve inter-penetrations by the smallest translations", unpile::cli::addRefine);
  add("perturb", "add Gaussian pose noise to the movable objects", unpile::cli::addPerturb);
  add("compare", "pose errors IPE, RPE (m) and PER (%) of a refined scene against the truth", unpile::cli::addCompare);
  add("generate", "a random pile settled by physics (Bullet) in a 20-foot container, on a floor or a pallet; "
      "many piles with --count", unpile::cli::addGenerate);
  add("oracle", "removal ground truth by simulation: what moves when each object is taken out",
      unpile::cli::addOracle);
  add("agree", "agreement of analyze (local and cascade) with the oracle on piles: confusion matrices, disagreements",
      unpile::cli::addAgree);
  add("scan", "simulated range scan (kinect, sr4000, fotonic-b70, lms200-tilt, ideal, custom): point cloud, "
      "visible fraction of each object", unpile::cli::addScan);
  add("dataset", "training rows for support classifiers: incomplete sets drawn from the visible layer of "
      "generated piles, pair features (thesis eq. 5.16), SUPP labels", unpile::cli::addDataset);
  add("learn", "train a support classifier (rf, svm, mlp, gbdt) on a dataset CSV: model file and test metrics",
      unpile::cli::addLearn);
  add("export", "the scene for MuJoCo (MJCF), ROS (URDF) or mesh tools (OBJ)", unpile::cli::addExport);
  add("view", "the pile in 3D as one HTML page: colours by removal cost, contacts, support arrows, the plan "
      "step by step, the cloud", unpile::cli::addView);
  add("worlds", "how many possible worlds of support N detected objects have, and how many are consistent "
      "(thesis Table 5.2)", unpile::cli::addWorlds);
  add("decide", "the object of least expected cost to remove when only some objects are detected: P(SUPP) from "
      "a support model, consistent possible worlds (thesis §5.3.3-5.4)", unpile::cli::addDecide);
  add("evaluate", "support classifiers and their decision makers on held-out piles: success rate, BER, ROC, "
      "entropy, MSE(cost) against random and highest-object DMs, learning curve (thesis §5.5.4)",
      unpile::cli::addEvaluate);

  // The app takes no positional argument: the first that is not an option names the command.
  for (int k = 1; k < argc; ++k) {
    const std::string word = argv[k];
    if (word.empty() || word[0] == '-') continue;
    if (std::find(names.begin(), names.end(), word) != names.end()) break;
    const std::string guess = unpile::cli::nearestName(word, names);
    std::cerr << "unpile: unknown command '" << word << "'"
              << (guess.empty() ? " (see unpile --help)" : "; did you mean '" + guess + "'?") << "\n";
    return 2;
  }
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
