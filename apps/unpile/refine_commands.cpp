// validate, refine, perturb and compare: the pose-refinement side (thesis ch. 4).
#include "commands.hpp"
#include "option_checks.hpp"

#include <unpile/core/error.hpp>
#include <unpile/io/scene_io.hpp>
#include <unpile/refine/perturb.hpp>
#include <unpile/refine/refine.hpp>
#include <unpile/report/reports.hpp>
#include <unpile/scene/overlaps.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

namespace unpile::cli {
namespace {

nlohmann::json overlapsJson(const std::vector<PairOverlap>& overlaps) {
  nlohmann::json list = nlohmann::json::array();
  for (const PairOverlap& o : overlaps) list.push_back({{"a", o.a_id}, {"b", o.b_id}, {"depth", o.penetration.depth}});
  return list;
}

}  // namespace

Action addValidate(CLI::App& app) {
  auto scene = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  app.add_option("scene", *scene, "scene file, or - for stdin")->required();
  app.add_option("--out", *out, "write the report here instead of stdout");
  return [=] {
    const SceneDocument doc = loadScene(*scene);
    const std::vector<PairOverlap> overlaps = findOverlaps(doc.scene);
    writeJson({{"valid", true},
               {"objects", doc.scene.objects.size()},
               {"movable", doc.scene.movableCount()},
               {"overlap_tolerance", kOverlapTolerance},
               {"overlaps", overlapsJson(overlaps)}},
              *out);
    return 0;
  };
}

Action addRefine(CLI::App& app) {
  auto scene = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto method = std::make_shared<std::string>("auto");
  auto options = std::make_shared<RefineOptions>();
  auto summary = std::make_shared<bool>(false);
  app.add_option("scene", *scene, "scene file, or - for stdin")->required();
  app.add_option("--out", *out, "write the refined scene here instead of stdout");
  app.add_option("--method", *method,
                 "auto (default: dls when it resolves a few overlaps at once, else slp), slp (all objects at once), "
                 "astar or dls (thesis Alg. 4.2, 4.3)")
      ->check(CLI::IsMember({"auto", "slp", "astar", "dls"}));
  app.add_option("--max-nodes", options->max_nodes, "visited-node budget of astar and dls")->check(positive());
  app.add_option("--max-depth", options->max_depth, "depth limit of dls")->check(positive());
  app.add_option("--max-iterations", options->max_iterations, "LP budget of slp")->check(positive());
  options->settle = true;  // a detected pile is analysed as `run` does: floating objects lowered
  app.add_flag("--settle,!--no-settle", options->settle,
               "afterwards lower every movable object straight down until it rests on something within 0.5 m "
               "below, directly or on objects that do; others stay and are named in \"unsupported\" (default; "
               "--no-settle: only remove the overlaps)");
  app.add_flag("--summary", *summary,
               "print a short human-readable summary on stdout (the scene then goes only to --out)");
  return [=] {
    const SceneDocument doc = loadScene(*scene);
    RefineOptions opts = *options;
    opts.method = refineMethodFromString(*method);
    const RefineResult result = refine(doc.scene, opts);
    nlohmann::json refined = relocated(sceneJson(doc, applyTranslations(doc.scene, result.translations)), doc, *out);
    refined["refinement"] = refinementJson(result);
    if (*summary) {
      if (!out->empty()) writeJson(refined, *out);  // first: a failing --out prints no summary
      std::cout << refineSummary(doc, result);
    } else {
      writeJson(refined, *out);
    }
    // Overlaps left within the budget are a result, not a failure: the scene is
    // written, the report says "success": false, and the user is told once.
    if (!result.success)
      std::fprintf(stderr,
                   "unpile refine: %s: overlaps remain (%d of %d pairs, total depth %.4f m) after %d %s; "
                   "the scene is written with \"success\": false\n",
                   doc.name.c_str(), result.remaining_overlaps, result.initial_overlaps, result.remaining_depth,
                   result.nodes, result.method == RefineMethod::kSlp ? "LPs" : "nodes");
    if (!result.unsupported_ids.empty())
      std::fprintf(stderr, "unpile refine: %s: %zu objects left where they were, no static object within %g m below "
                   "them (see \"unsupported\")\n", doc.name.c_str(), result.unsupported_ids.size(), kSettleReach);
    if (result.settle_lps > 0 && !result.settle_complete)
      std::fprintf(stderr, "unpile refine: %s: settling stopped at its limit of %d LPs with objects still moving\n",
                   doc.name.c_str(), kSettleMaxLps);
    return 0;
  };
}

Action addPerturb(CLI::App& app) {
  auto scene = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto options = std::make_shared<PerturbOptions>();
  app.add_option("scene", *scene, "scene file, or - for stdin")->required();
  app.add_option("--out", *out, "write the noisy scene here instead of stdout");
  app.add_option("--sigma-t", options->sigma_translation, "std. dev. of each translation component, m")
      ->check(nonNegative());
  app.add_option("--sigma-r", options->sigma_rotation_deg, "std. dev. of each Euler angle, degrees")
      ->check(nonNegative());
  app.add_option("--seed", options->seed, "random seed")->check(seedValue());
  return [=] {
    const SceneDocument doc = loadScene(*scene);
    writeJson(relocated(sceneJson(doc, perturb(doc.scene, *options)), doc, *out), *out);
    return 0;
  };
}

Action addCompare(CLI::App& app) {
  auto refined = std::make_shared<std::string>();
  auto truth = std::make_shared<std::string>();
  auto initial = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  app.footer("Thesis eqs. 4.3-4.5, over the movable objects matched by id: IPE and RPE are the summed distances "
             "of the noisy and of the refined positions from the true ones (m; orientation is not counted), "
             "PER = (IPE - RPE) / IPE * 100 (%). The report names these units in \"units\".");
  app.add_option("scene", *refined, "refined scene")->required();
  app.add_option("truth", *truth, "ground-truth scene")->required();
  app.add_option("--initial", *initial, "the noisy scene the refinement started from")->required();
  app.add_option("--out", *out, "write the report here instead of stdout");
  return [=] {
    const SceneDocument r = loadScene(*refined), t = loadScene(*truth), d = loadScene(*initial);
    for (const SceneObject& o : t.scene.objects)
      if (!o.is_static && (!r.scene.find(o.id) || !d.scene.find(o.id)))
        throw InputError(r.scene.find(o.id) ? *initial : *refined, o.id, "id", "object of the truth scene is missing");
    const PoseError e = poseError(r.scene, t.scene, d.scene);
    // Thesis eqs. 4.3-4.5: IPE and RPE sum translation errors only (no rotation), PER is their relative change.
    writeJson({{"ipe", e.ipe}, {"rpe", e.rpe}, {"per", e.per}, {"units", {{"ipe", "m"}, {"rpe", "m"}, {"per", "%"}}}},
              *out);
    return 0;
  };
}

}  // namespace unpile::cli
