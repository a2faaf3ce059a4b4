#pragma once
// What the viewer's page shows (web/src/viewer.js): objects as posed convex
// parts with their colour by removal cost, contact regions, direct support
// relations, plan steps and cloud points, all in unpile's z-up frame.
#include <unpile/io/scene_io.hpp>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace unpile::cli {

struct NamedJson {  // a report as read, with its file name for errors
  std::string name;
  nlohmann::json json;
};

// Throws InputError naming the report's file and field when a report is not an
// analysis (`unpile analyze`) or plan (`unpile plan`) of this scene.
nlohmann::json viewData(const SceneDocument& doc, const std::optional<NamedJson>& analysis,
                        const std::optional<NamedJson>& plan, const Vec3List& cloud_points);

// The page with `data` in place: every '<' in the JSON escaped, so no string
// in it can end the script element.
std::string viewerHtml(const nlohmann::json& data);

}  // namespace unpile::cli
