#pragma once
// Reading and writing scene files (docs/format.md, "Scene file").
//
// A scene is read into unpile's internal z-up frame: a scene with another "up"
// is rotated so that its up becomes +z, which makes y-up and z-up scenes give
// the same answers by construction. Writing rotates back and changes only the
// poses that moved, so unknown fields and the author's notation survive.
#include <unpile/scene/scene.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace unpile {

struct SceneDocument {
  std::string name;                // file name as given ("-" for stdin), used in errors
  nlohmann::json json;             // the file as read
  Scene scene;                     // internal z-up frame, container objects appended
  Quat q_IS = Quat::Identity();    // rotation from the file's frame S to the internal frame I
  std::vector<int> object_of_entry;  // scene index of json["objects"][k]
  std::optional<Vec3> container_position;  // internal frame, when the file has a container preset
  // Unknown fields one edit away from a known one ("positon"): kept, but likely typos.
  std::vector<std::string> warnings;
};

// Throws InputError naming file, object and field on any bad input.
SceneDocument readScene(const std::string& path);
SceneDocument parseScene(const nlohmann::json& json, const std::string& name);
// The text of a scene file, read as readScene reads a file named `name`.
SceneDocument parseSceneText(const std::string& text, const std::string& name);
// Any other JSON input (a dataset index, an oracle or agree report), read with
// the scene reader's guards (nesting, numbers out of range): InputError naming the file.
nlohmann::json readJsonFile(const std::string& path);

// The folder that the files a scene names (mesh shapes, the cloud) are read
// from when their names are relative: the scene file's own folder, the working
// folder for stdin ("-") or a bare file name.
std::filesystem::path sceneFolder(const std::string& scene_name);

// The document's JSON with the poses of `scene` (same objects, possibly moved).
nlohmann::json sceneJson(const SceneDocument& doc, const Scene& scene);

// A new z-up scene file for a scene built in code. Objects added by a container
// preset are written as {"container": {"type": "iso20"}} when `iso20_container`;
// boxes are written as boxes, every other part as its convex vertices.
nlohmann::json newSceneJson(const Scene& scene, bool iso20_container);

// Scene JSON of `doc` as it is to be written to `destination` ("" or "-":
// stdout, read from the working folder): the files it names relative to its own
// folder (the cloud, mesh shapes and parts) renamed relative to the destination's.
nlohmann::json relocated(nlohmann::json scene_json, const SceneDocument& doc, const std::string& destination);

// Poses in the file's frame, for reports.
Vec3 toFileFrame(const SceneDocument& doc, const Vec3& v_I);

// Writes JSON to `path` ("-" or empty: stdout). A file is written whole or not at
// all: the text goes to a temporary file beside it that is then renamed.
void writeJson(const nlohmann::json& json, const std::string& path);
void writeText(const std::string& text, const std::string& path);
// Throws std::runtime_error when `path` could not be written (no such folder, a
// folder, no permission): commands with several outputs check them all before
// writing the first, so a failure leaves none behind.
void checkWritable(const std::string& path);
// Removes what a killed writer left: the temporaries of writeJson/writeText
// (.NAME.unpile-tmp.PID) whose process is gone, beside `path` (of that file only) or, for
// removeStaleTemporariesIn, of every file in `folder` (one that unpile owns: a
// dataset or oracle folder). A temporary of a process still running is kept.
void removeStaleTemporaries(const std::string& path);
void removeStaleTemporariesIn(const std::string& folder);

}  // namespace unpile
