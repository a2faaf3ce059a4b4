// view: the pile, its analysis and its plan as one self-contained HTML page
// (three.js bundled in at build time: web/, apps/unpile/CMakeLists.txt).
#include "commands.hpp"
#include "option_checks.hpp"
#include "view_data.hpp"

#include <unpile/core/error.hpp>
#include <unpile/sensing/scene_cloud.hpp>

#include <algorithm>
#include <memory>

namespace unpile::cli {
namespace {

struct ViewArgs {
  std::string scene, report, plan, out;
  int cloud_points = 100000;
};

// The scene's "cloud" in unpile's frame, every k-th point so that at most `limit` are kept.
Vec3List sceneCloud(const SceneDocument& doc, int limit) {
  if (limit == 0) return {};
  const Vec3List points = readSceneCloud(doc).value_or(Vec3List{});
  const std::size_t stride = (points.size() + limit - 1) / limit;
  Vec3List out;
  for (std::size_t k = 0; k < points.size(); k += std::max<std::size_t>(stride, 1))
    out.push_back(points[k]);
  return out;
}

}  // namespace

Action addView(CLI::App& app) {
  auto a = std::make_shared<ViewArgs>();
  app.add_option("scene", a->scene, "scene file, or - for stdin")->required();
  app.add_option("--report", a->report, "an analysis of the scene (unpile analyze): colours by cost, contacts, "
                 "support arrows, the clicked object's supports");
  app.add_option("--plan", a->plan, "an unloading plan of the scene (unpile plan): a slider removes its steps");
  app.add_option("--out", a->out, "the HTML page (opens from file://, no network needed)")->required();
  app.add_option("--cloud-points", a->cloud_points, "draw at most this many points of the scene's \"cloud\" "
                 "(evenly thinned); 0 draws none")
      ->check(between(0, 10000000));
  return [a] {
    checkWritable(a->out);
    const SceneDocument doc = loadScene(a->scene);
    std::optional<NamedJson> report, plan;
    if (!a->report.empty()) report = NamedJson{a->report, readJsonFile(a->report)};
    if (!a->plan.empty()) plan = NamedJson{a->plan, readJsonFile(a->plan)};
    writeText(viewerHtml(viewData(doc, report, plan, sceneCloud(doc, a->cloud_points))), a->out);
    return 0;
  };
}

}  // namespace unpile::cli
