// Fuzz harness: the scene reader on arbitrary text. Bad input must end in
// InputError (exit 2 in the CLI), never a crash; a scene that reads is written
// back and read again to the same objects.
#include <unpile/core/error.hpp>
#include <unpile/io/scene_io.hpp>

#include "fuzz_input.hpp"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace unpile;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const SceneDocument doc = parseSceneText(text, "fuzz.json");
    const SceneDocument again = parseScene(sceneJson(doc, doc.scene), "written.json");
    FUZZ_CHECK(again.scene.objects.size() == doc.scene.objects.size());
    for (size_t i = 0; i < doc.scene.objects.size(); ++i) {
      FUZZ_CHECK(again.scene.objects[i].id == doc.scene.objects[i].id);
      FUZZ_CHECK(again.scene.objects[i].is_static == doc.scene.objects[i].is_static);
    }
  } catch (const InputError&) {
  }
  return 0;
}
