#pragma once
// What the binding files share: the scene as Python holds it, ids, option errors.
#include <unpile/io/scene_io.hpp>

#include <pybind11/pybind11.h>

#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

namespace unpile::python {

// A scene document. Edits rewrite its JSON and read it again with the library's
// reader, so validation and error messages are the reader's and a failed edit
// leaves the scene as it was. Results keep the document they were computed on
// (shared, never changed: an edit makes a new one).
class PyScene {
 public:
  explicit PyScene(SceneDocument doc) : doc_(std::make_shared<const SceneDocument>(std::move(doc))) {}

  const SceneDocument& doc() const { return *doc_; }
  std::shared_ptr<const SceneDocument> shared() const { return doc_; }
  void reread(const nlohmann::json& json) {
    doc_ = std::make_shared<const SceneDocument>(parseScene(json, doc_->name));
  }

 private:
  std::shared_ptr<const SceneDocument> doc_;
};

// The scene index of `id`; KeyError when there is none.
inline int indexOf(const Scene& scene, const std::string& id) {
  const std::optional<int> i = scene.find(id);
  if (!i) throw pybind11::key_error("no object '" + id + "' in the scene");
  return *i;
}

// ValueError "unpile.COMMAND: OPTION: PROBLEM" for a keyword argument out of range.
[[noreturn]] inline void badOption(const std::string& command, const std::string& option, const std::string& problem) {
  throw pybind11::value_error("unpile." + command + ": " + option + ": " + problem);
}

inline void requireOneOf(const std::string& command, const std::string& option, const std::string& value,
                         std::initializer_list<const char*> allowed) {
  std::string names;
  for (const char* a : allowed) {
    if (value == a) return;
    names += (names.empty() ? "" : ", ") + std::string(a);
  }
  badOption(command, option, "unknown value '" + value + "' (" + names + ")");
}

// A vector of the internal frame as [x, y, z] in the scene file's frame.
inline std::vector<double> fileFrameList(const SceneDocument& doc, const Vec3& v_I) {
  const Vec3 v = toFileFrame(doc, v_I);
  return {v.x(), v.y(), v.z()};
}

void bindScene(pybind11::module_& m);
void bindAnalysis(pybind11::module_& m);
void bindRefine(pybind11::module_& m);
void bindSimulation(pybind11::module_& m);
void bindScan(pybind11::module_& m);

}  // namespace unpile::python
