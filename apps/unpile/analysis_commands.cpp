// analyze, plan and run: support analysis and decision (thesis §5.2, §5.4).
#include "commands.hpp"
#include "reports.hpp"

#include <unpile/decision/decision.hpp>
#include <unpile/io/scene_io.hpp>
#include <unpile/refine/refine.hpp>

#include <iostream>
#include <memory>

namespace unpile::cli {
namespace {

struct AnalysisFlags {
  std::string analysis = "cascade";
  AnalysisOptions options;
};

void addAnalysisOptions(CLI::App& app, AnalysisFlags& flags) {
  app.add_option("--analysis", flags.analysis, "cascade (default: removals cascade, joint equilibrium) or local "
                                               "(thesis Alg. 5.2 with transitive closure)")
      ->check(CLI::IsMember({"cascade", "local"}));
  app.add_option("--contact-tolerance", flags.options.contacts.tolerance,
                 "gap or penetration within which objects touch, m (default 0.005)")
      ->check(CLI::PositiveNumber);
  app.add_option("--vertical-tolerance-deg", flags.options.support.statics.vertical_plane_tolerance_deg,
                 "separating planes this close to vertical give no ACT relation (default 1)")
      ->check(CLI::Range(0.0, 45.0));
  app.add_option("--friction-edges", flags.options.support.statics.friction_cone_edges,
                 "edges of the inscribed friction pyramid (default 8)")
      ->check(CLI::Range(3, 64));
  app.add_flag("--side-friction", flags.options.support.statics.side_friction,
               "allow friction across vertical contacts (off: thesis §5.2.3, only normal forces there)");
  app.add_option("--threads", flags.options.support.threads, "removals analysed in parallel (default: all cores)")
      ->check(CLI::NonNegativeNumber);
}

AnalysisOptions resolved(const AnalysisFlags& flags) {
  AnalysisOptions o = flags.options;
  o.support.analysis = flags.analysis == "local" ? SupportAnalysis::kLocal : SupportAnalysis::kCascade;
  return o;
}

}  // namespace

Action addAnalyze(CLI::App& app) {
  auto scene = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>("json");
  auto flags = std::make_shared<AnalysisFlags>();
  app.add_option("scene", *scene, "scene file, or - for stdin")->required();
  app.add_option("--out", *out, "write the report here instead of stdout");
  app.add_option("--format", *format, "json (default) or table (objects grouped by cost, like thesis Table 5.5)")
      ->check(CLI::IsMember({"json", "table"}));
  addAnalysisOptions(app, *flags);
  return [=] {
    const SceneDocument doc = readScene(*scene);
    const AnalysisOptions options = resolved(*flags);
    const SceneAnalysis analysis = analyzeScene(doc.scene, options);
    if (*format == "table") writeText(costTable(doc, analysis), *out);
    else writeJson(analysisJson(doc, analysis), *out);
    return 0;
  };
}

Action addPlan(CLI::App& app) {
  auto scene = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto flags = std::make_shared<AnalysisFlags>();
  app.add_option("scene", *scene, "scene file, or - for stdin")->required();
  app.add_option("--out", *out, "write the plan here instead of stdout");
  addAnalysisOptions(app, *flags);
  return [=] {
    const SceneDocument doc = readScene(*scene);
    writeJson(planJson(doc, planUnloading(doc.scene, resolved(*flags))), *out);
    return 0;
  };
}

Action addRun(CLI::App& app) {
  auto scene = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto flags = std::make_shared<AnalysisFlags>();
  auto no_settle = std::make_shared<bool>(false);
  app.add_option("scene", *scene, "scene file of detected objects, or - for stdin")->required();
  app.add_flag("--no-settle", *no_settle, "do not lower floating objects onto their supports after refining");
  app.add_option("--out", *out, "also write the whole report (refined scene, analysis, plan) as JSON here");
  addAnalysisOptions(app, *flags);
  return [=] {
    const SceneDocument doc = readScene(*scene);
    const AnalysisOptions options = resolved(*flags);
    RefineOptions refine_options;
    refine_options.settle = !*no_settle;
    const RefineResult refined = refine(doc.scene, refine_options);
    const Scene consistent = applyTranslations(doc.scene, refined.translations);
    const SceneAnalysis analysis = analyzeScene(consistent, options);
    const Plan plan = planUnloading(consistent, options);
    std::cout << runSummary(doc, refined, consistent, analysis, plan);
    if (!out->empty()) {
      nlohmann::json report = {{"refinement", refinementJson(refined)},
                               {"scene", sceneJson(doc, consistent)},
                               {"analysis", analysisJson(doc, analysis)},
                               {"plan", planJson(doc, plan)}};
      writeJson(report, *out);
    }
    return 0;
  };
}

}  // namespace unpile::cli
