// analyze, plan and run: support analysis and decision (thesis §5.2, §5.4).
#include "analysis_options.hpp"
#include "commands.hpp"
#include "option_checks.hpp"
#include "progress_bar.hpp"

#include <unpile/decision/decision.hpp>
#include <unpile/io/scene_io.hpp>
#include <unpile/refine/refine.hpp>
#include <unpile/report/reports.hpp>
#include <unpile/report/support_graph.hpp>
#include <unpile/simulation/verify.hpp>

#include <iostream>
#include <memory>

namespace unpile::cli {

Action addAnalyze(CLI::App& app) {
  auto scene = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>("json");
  auto flags = std::make_shared<AnalysisFlags>();
  app.add_option("scene", *scene, "scene file, or - for stdin")->required();
  app.add_option("--out", *out, "write the report here instead of stdout");
  app.add_option("--format", *format,
                 "json (default), table (objects grouped by cost, like thesis Table 5.5) or dot (the support graph "
                 "for Graphviz: dot -Tsvg)")
      ->check(CLI::IsMember({"json", "table", "dot"}));
  auto verify = std::make_shared<int>(0);
  auto progress = std::make_shared<bool>(false);
  addAnalysisOptions(app, *flags);
  app.add_flag("--progress", *progress, "show a progress bar on stderr even when it is not a terminal");
  app.add_option("--verify", *verify,
                 "also simulate the removal of the K best candidates (Bullet, as the oracle does); an object is "
                 "then safe only if nothing moved (\"verified_moved\" in the report)")
      ->check(between(0, 10000));
  return [=] {
    const SceneDocument doc = loadScene(*scene);
    AnalysisOptions options = resolved(*flags);
    ProgressBar bar(*progress, "analyze", "removals");
    options.support.progress = [&](int done, int total) { bar.update(done, total); };
    SceneAnalysis analysis = analyzeScene(doc.scene, options);
    bar.finish();
    if (*verify > 0) {
      VerifyOptions v;
      v.candidates = *verify;
      v.oracle.threads = options.support.threads;
      verifyRemovals(doc.scene, analysis, v);
    }
    if (*format == "table") writeText(costTable(analysis), *out);
    else if (*format == "dot") writeText(supportGraphDot(doc.scene, analysis), *out);
    else writeJson(analysisJson(doc, analysis), *out);
    return 0;
  };
}

Action addPlan(CLI::App& app) {
  auto scene = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>("json");
  auto flags = std::make_shared<AnalysisFlags>();
  app.add_option("scene", *scene, "scene file, or - for stdin")->required();
  app.add_option("--out", *out, "write the plan here instead of stdout");
  app.add_option("--format", *format, "json or table (the steps, then the outcome)")
      ->check(CLI::IsMember({"json", "table"}));
  addAnalysisOptions(app, *flags);
  return [=] {
    const SceneDocument doc = loadScene(*scene);
    const Plan plan = planUnloading(doc.scene, resolved(*flags));
    if (*format == "table") writeText(planTable(plan), *out);
    else writeJson(planJson(plan), *out);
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
    const SceneDocument doc = loadScene(*scene);
    const AnalysisOptions options = resolved(*flags);
    RefineOptions refine_options;
    refine_options.settle = !*no_settle;
    const RefineResult refined = refine(doc.scene, refine_options);
    const Scene consistent = applyTranslations(doc.scene, refined.translations);
    const SceneAnalysis analysis = analyzeScene(consistent, options);
    const Plan plan = planUnloading(consistent, options);
    std::cout << runSummary(doc, refined, analysis, plan);
    if (!out->empty()) {
      nlohmann::json report = {{"refinement", refinementJson(refined)},
                               {"scene", sceneJson(doc, consistent)},
                               {"analysis", analysisJson(doc, analysis)},
                               {"plan", planJson(plan)}};
      writeJson(report, *out);
    }
    return 0;
  };
}

}  // namespace unpile::cli
