// Bad scene files: each kind is rejected with an InputError whose message is one
// line naming the file, the object id (when the object has one) and the field.
#include <unpile/core/error.hpp>
#include <unpile/io/scene_io.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <unistd.h>

namespace unpile {
namespace {

using nlohmann::json;

// A valid object with one field replaced.
std::string box(const std::string& id, const std::string& shape = R"({"type": "box", "size": [1, 1, 1]})",
                const std::string& pose = R"({"position": [0, 0, 0.5]})", const std::string& extra = "") {
  return R"({"id": ")" + id + R"(", "shape": )" + shape + R"(, "pose": )" + pose + extra + "}";
}
std::string scene(const std::string& objects, const std::string& top = "") {
  return "{" + top + R"("objects": [)" + objects + "]}";
}
std::string shape(const std::string& s) { return scene(box("B1", s)); }
std::string pose(const std::string& p) { return scene(box("B1", R"({"type": "box", "size": [1, 1, 1]})", p)); }
std::string field(const std::string& f) {
  return scene(box("B1", R"({"type": "box", "size": [1, 1, 1]})", R"({"position": [0, 0, 0.5]})", ", " + f));
}

// `n` boxes "B0".."B<n-1>", side by side (the limit on objects per file).
std::string manyBoxes(int n) {
  std::string objects;
  for (int i = 0; i < n; ++i) {
    if (i > 0) objects += ", ";
    std::string id = "B", position = R"({"position": [)";
    id += std::to_string(i);
    position += std::to_string(0.2 * i) + ", 0, 0.05]}";
    objects += box(id, R"({"type": "box", "size": [0.1, 0.1, 0.1]})", position);
  }
  return objects;
}
// `n` points on a unit circle and two poles, as a JSON list (the limit on convex vertices).
std::string manyPoints(int n) {
  std::string list = "[[0, 0, 1], [0, 0, -1]";
  for (int i = 2; i < n; ++i)
    list += ", [" + std::to_string(std::cos(i * 1e-4)) + ", " + std::to_string(std::sin(i * 1e-4)) + ", 0]";
  return list + "]";
}

struct BadCase {
  const char* name;
  std::string text;
  std::string object;  // "" when the fault is outside any object or the object has no id
  std::string field;   // "" when the file as a whole is at fault
  std::string problem = "";  // a word the message must contain, when it matters
};

std::vector<BadCase> badCases() {
  const std::string ok = box("ok");
  const std::string box_shape = R"({"type": "box", "size": [1, 1, 1]})";
  return {
      {"unreadable_json", R"({"objects": [)", "", "", "unreadable JSON"},
      {"trailing_garbage", scene(ok) + " x", "", "", "unreadable JSON"},
      {"empty_file", "", "", "", "unreadable JSON"},
      {"top_level_array", "[1, 2]", "", "(top level)"},
      {"missing_objects", R"({"up": [0, 0, 1]})", "", "objects", "missing"},
      {"objects_not_array", R"({"objects": {"id": "a"}})", "", "objects"},
      {"object_not_object", scene(ok + ", 5"), "", "objects[1]"},
      {"missing_id", scene(ok + R"(, {"shape": {"type": "box", "size": [1, 1, 1]}, "pose": {"position": [0, 0, 0]}})"),
       "", "objects[1].id", "missing"},
      {"empty_id", scene(box("")), "", "objects[0].id", "empty"},
      {"id_not_string", scene(R"({"id": 7, "shape": {"type": "box", "size": [1, 1, 1]}, "pose": {"position": [0, 0, 0]}})"),
       "", "objects[0].id"},
      {"duplicate_id", scene(box("a") + ", " + box("b") + ", " + box("a")), "a", "id", "duplicate"},
      {"id_clashes_with_container", scene(ok + ", " + box("wall_back"), R"("container": {"type": "iso20"}, )"),
       "wall_back", "id", "duplicate"},
      {"missing_shape", scene(R"({"id": "B1", "pose": {"position": [0, 0, 0]}})"), "B1", "shape", "missing"},
      {"shape_not_object", shape(R"("box")"), "B1", "shape"},
      {"missing_shape_type", shape(R"({"size": [1, 1, 1]})"), "B1", "shape.type", "missing"},
      {"shape_type_not_string", shape(R"({"type": 3, "size": [1, 1, 1]})"), "B1", "shape.type"},
      {"unknown_shape_type", shape(R"({"type": "sphere", "radius": 1})"), "B1", "shape.type", "sphere"},
      {"box_missing_size", shape(R"({"type": "box"})"), "B1", "shape.size", "missing"},
      {"box_size_two_numbers", shape(R"({"type": "box", "size": [1, 1]})"), "B1", "shape.size"},
      {"box_size_four_numbers", shape(R"({"type": "box", "size": [1, 1, 1, 1]})"), "B1", "shape.size"},
      {"box_size_string", shape(R"({"type": "box", "size": "1x1x1"})"), "B1", "shape.size"},
      {"box_size_element_string", shape(R"({"type": "box", "size": [1, "2", 1]})"), "B1", "shape.size[1]"},
      {"box_size_zero", shape(R"({"type": "box", "size": [1, 0, 1]})"), "B1", "shape.size", "positive"},
      {"box_size_negative", shape(R"({"type": "box", "size": [1, 1, -0.5]})"), "B1", "shape.size", "positive"},
      {"cylinder_negative_radius", shape(R"({"type": "cylinder", "radius": -0.1, "height": 1})"), "B1",
       "shape.radius", "positive"},
      {"cylinder_zero_height", shape(R"({"type": "cylinder", "radius": 0.1, "height": 0})"), "B1", "shape.height"},
      {"cylinder_missing_radius", shape(R"({"type": "cylinder", "height": 1})"), "B1", "shape.radius", "missing"},
      {"barrel_mid_below_radius", shape(R"({"type": "barrel", "radius": 0.3, "radius_mid": 0.2, "height": 1})"),
       "B1", "shape.radius_mid"},
      {"barrel_missing_radius_mid", shape(R"({"type": "barrel", "radius": 0.3, "height": 1})"), "B1",
       "shape.radius_mid", "missing"},
      {"segments_too_few", shape(R"({"type": "cylinder", "radius": 0.1, "height": 1, "segments": 2})"), "B1",
       "shape.segments"},
      {"segments_not_integer", shape(R"({"type": "cylinder", "radius": 0.1, "height": 1, "segments": 8.5})"), "B1",
       "shape.segments", "integer"},
      {"segments_string", shape(R"({"type": "barrel", "radius": 0.1, "radius_mid": 0.2, "height": 1, "segments": "8"})"),
       "B1", "shape.segments"},
      {"segments_beyond_int", shape(R"({"type": "cylinder", "radius": 0.1, "height": 1, "segments": 4294967299})"),
       "B1", "shape.segments"},
      {"convex_three_vertices", shape(R"({"type": "convex", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]})"), "B1",
       "shape.vertices", "4"},
      {"convex_coplanar", shape(R"({"type": "convex", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0.5, 0.2, 0]]})"),
       "B1", "shape.vertices", "coplanar"},
      {"convex_repeated_point", shape(R"({"type": "convex", "vertices": [[1, 2, 3], [1, 2, 3], [1, 2, 3], [1, 2, 3]]})"),
       "B1", "shape.vertices"},
      {"convex_vertex_two_numbers", shape(R"({"type": "convex", "vertices": [[0, 0, 0], [1, 0], [0, 1, 0], [0, 0, 1]]})"),
       "B1", "shape.vertices[1]"},
      {"convex_vertices_not_array", shape(R"({"type": "convex", "vertices": 4})"), "B1", "shape.vertices"},
      {"compound_part_compound",
       shape(R"({"type": "compound", "parts": [{"type": "compound", "parts": [{"type": "box", "size": [1, 1, 1]}]}]})"),
       "B1", "shape.parts[0].type", "compound"},
      {"compound_no_parts", shape(R"({"type": "compound", "parts": []})"), "B1", "shape.parts"},
      {"compound_bad_part_size",
       shape(R"({"type": "compound", "parts": [{"type": "box", "size": [1, 1, 1]}, {"type": "box", "size": [1, -1, 1]}]})"),
       "B1", "shape.parts[1].size"},
      {"compound_part_pose_without_position",
       shape(R"({"type": "compound", "parts": [{"type": "box", "size": [1, 1, 1], "pose": {"rpy": [0, 0, 1]}}]})"), "B1",
       "shape.parts[0].pose.position", "missing"},
      {"missing_pose", scene(R"({"id": "B1", "shape": {"type": "box", "size": [1, 1, 1]}})"), "B1", "pose", "missing"},
      {"pose_not_object", pose("[0, 0, 0]"), "B1", "pose"},
      {"missing_position", pose(R"({"orientation": [0, 0, 0, 1]})"), "B1", "pose.position", "missing"},
      {"position_two_numbers", pose(R"({"position": [0, 0]})"), "B1", "pose.position"},
      {"position_null_element", pose(R"({"position": [0, null, 0]})"), "B1", "pose.position[1]"},
      {"orientation_three_numbers", pose(R"({"position": [0, 0, 0], "orientation": [0, 0, 1]})"), "B1",
       "pose.orientation"},
      {"orientation_string_element", pose(R"({"position": [0, 0, 0], "orientation": [0, 0, "z", 1]})"), "B1",
       "pose.orientation[2]"},
      {"zero_quaternion", pose(R"({"position": [0, 0, 0], "orientation": [0, 0, 0, 0]})"), "B1", "pose.orientation",
       "zero"},
      {"orientation_and_rpy", pose(R"({"position": [0, 0, 0], "orientation": [0, 0, 0, 1], "rpy": [0, 0, 0]})"), "B1",
       "pose.orientation", "rpy"},
      {"rpy_two_numbers", pose(R"({"position": [0, 0, 0], "rpy": [0, 0]})"), "B1", "pose.rpy"},
      {"mass_negative", field(R"("mass": -1)"), "B1", "mass"},
      {"mass_zero", field(R"("mass": 0)"), "B1", "mass", "positive"},
      {"mass_min_above_max", field(R"("mass": [5, 2])"), "B1", "mass", "exceeds"},
      {"mass_three_numbers", field(R"("mass": [1, 2, 3])"), "B1", "mass"},
      {"mass_range_negative", field(R"("mass": [-1, 2])"), "B1", "mass[0]"},
      {"mass_string", field(R"("mass": "heavy")"), "B1", "mass"},
      {"friction_negative", field(R"("friction": -0.1)"), "B1", "friction", "negative"},
      {"friction_string", field(R"("friction": "high")"), "B1", "friction"},
      {"static_string", field(R"("static": "yes")"), "B1", "static"},
      {"static_number", field(R"("static": 1)"), "B1", "static"},
      {"up_zero", scene(ok, R"("up": [0, 0, 0], )"), "", "up", "zero"},
      {"up_two_numbers", scene(ok, R"("up": [0, 1], )"), "", "up"},
      {"defaults_mass_bad", scene(ok, R"("defaults": {"mass": [3, 1]}, )"), "", "defaults.mass"},
      {"defaults_friction_negative", scene(ok, R"("defaults": {"friction": -1}, )"), "", "defaults.friction"},
      {"defaults_not_object", scene(ok, R"("defaults": 3, )"), "", "defaults"},
      {"container_unknown_type", scene(ok, R"("container": {"type": "iso40"}, )"), "", "container.type", "iso40"},
      {"container_missing_type", scene(ok, R"("container": {"position": [0, 0, 0]}, )"), "", "container.type"},
      {"container_bad_position", scene(ok, R"("container": {"type": "iso20", "position": [0, 0]}, )"), "",
       "container.position"},
      {"infinite_position", pose(R"({"position": [0, 0, 1e999]})"), "B1", "pose.position[2]", "finite"},
      {"infinite_before_id",
       scene(ok + R"(, {"shape": {"type": "box", "size": [1, -1e999, 1]}, "pose": {"position": [0, 0, 0]}, "id": "late"})"),
       "late", "shape.size[1]", "finite"},
      {"infinite_integer_literal", field(R"("friction": 1)" + std::string(400, '0')), "B1", "friction", "finite"},
      {"infinite_unknown_field", field(R"("extra": {"weights": [1, -1E+999]})"), "B1", "extra.weights[1]", "finite"},
      {"infinite_top_level", scene(ok, R"("meta": {"scale": 1e999}, )"), "", "meta.scale", "finite"},
      {"infinite_in_object_without_id", scene(R"({"pose": {"position": [1e999, 0, 0]}})"), "",
       "objects[0].pose.position[0]", "finite"},
      // Beyond the limits of docs/format.md, where CLP and Bullet abort or lose precision.
      {"nested_too_deep", R"({"objects": [], "x": )" + std::string(40000, '[') + std::string(40000, ']') + "}", "", "",
       "nested deeper than 256"},
      {"box_size_huge", shape(R"({"type": "box", "size": [1e300, 1, 1]})"), "B1", "shape.size[0]",
       "between 1e-06 and 1000 m"},
      {"box_size_below_sliver_limit", shape(R"({"type": "box", "size": [1, 1e-9, 1]})"), "B1", "shape.size[1]",
       "between"},
      {"cylinder_radius_huge", shape(R"({"type": "cylinder", "radius": 1e4, "height": 1})"), "B1", "shape.radius",
       "between"},
      {"barrel_height_huge", shape(R"({"type": "barrel", "radius": 0.3, "radius_mid": 0.4, "height": 5e3})"), "B1",
       "shape.height", "between"},
      {"convex_vertex_far", shape(R"({"type": "convex", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1e4]]})"),
       "B1", "shape.vertices[3][2]", "between"},
      {"mass_huge", field(R"("mass": 1e300)"), "B1", "mass", "between 0.001 and 100000 kg"},
      {"mass_range_huge", field(R"("mass": [1, 1e50])"), "B1", "mass[1]", "between"},
      {"mass_tiny", field(R"("mass": 1e-9)"), "B1", "mass", "between"},
      {"friction_huge", field(R"("friction": 100)"), "B1", "friction", "between 0 and 10, got 100"},
      {"position_far", pose(R"({"position": [1e300, 0, 0]})"), "B1", "pose.position[0]", "between -1e+06 and 1e+06 m"},
      {"named_position_far", pose(R"({"position": {"x": 0, "y": -2e6, "z": 0}})"), "B1", "pose.position.y", "between"},
      {"container_far", scene(ok, R"("container": {"type": "iso20", "position": [1e300, 0, 0]}, )"), "",
       "container.position[0]", "between"},
      {"too_many_objects", scene(manyBoxes(10001)), "", "objects", "at most 10000 objects, got 10001"},
      {"convex_too_many_vertices", shape(R"({"type": "convex", "vertices": )" + manyPoints(100001) + "}"), "B1",
       "shape.vertices", "at most 100000 vertices"},
      {"too_many_segments", shape(R"({"type": "cylinder", "radius": 0.2, "height": 0.5, "segments": 1025})"), "B1",
       "shape.segments", "between 3 and 1024"},
  };
}

class SceneErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("unpile_io_errors_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / (name + ".json")).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  std::filesystem::path dir_;
};

// The message InputError builds: "<file>: object '<id>': field '<path>': <problem>".
void expectNames(const std::string& message, const std::string& file, const std::string& object,
                 const std::string& field, const std::string& problem) {
  EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
  EXPECT_EQ(message.rfind(file + ": ", 0), 0u) << "does not start with the file name: " << message;
  if (object.empty()) {
    EXPECT_EQ(message.find("object '"), std::string::npos) << message;
  } else {
    EXPECT_NE(message.find("object '" + object + "'"), std::string::npos) << message;
  }
  if (field.empty()) {
    EXPECT_EQ(message.find("field '"), std::string::npos) << message;
  } else {
    EXPECT_NE(message.find("field '" + field + "'"), std::string::npos) << message;
  }
  if (!problem.empty()) {
    EXPECT_NE(message.find(problem), std::string::npos) << message;
  }
}

TEST_F(SceneErrors, EveryKindOfBadInputNamesFileObjectAndField) {
  const std::vector<BadCase> cases = badCases();
  std::set<std::string> names;
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    ASSERT_TRUE(names.insert(c.name).second) << "duplicate case name";
    const std::string path = write(c.name, c.text);
    try {
      readScene(path);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const InputError& e) {
      expectNames(e.what(), path, c.object, c.field, c.problem);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "threw something other than InputError: " << e.what();
    }
  }
}

TEST_F(SceneErrors, TheValidBaseOfEveryCaseIsAccepted) {
  // Each case above breaks exactly one thing; these are the same scenes unbroken.
  const std::string box_shape = R"({"type": "box", "size": [1, 1, 1]})";
  const std::vector<std::string> good = {
      scene(box("ok")),
      scene(box("ok") + ", " + box("other"), R"("container": {"type": "iso20"}, "up": [0, 0, 1], )"),
      shape(R"({"type": "cylinder", "radius": 0.1, "height": 1, "segments": 3})"),
      shape(R"({"type": "barrel", "radius": 0.2, "radius_mid": 0.3, "height": 1, "segments": 8})"),
      shape(R"({"type": "convex", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]})"),
      shape(R"({"type": "compound", "parts": [{"type": "box", "size": [1, 1, 1], "pose": {"position": [0, 0, 0], "rpy": [0, 0, 1]}}]})"),
      pose(R"({"position": [0, 0, 1e6], "orientation": [0, 0, 0, 3]})"),
      field(R"("mass": [2, 2], "friction": 0, "static": false, "extra": {"weights": [1, 1e-999]})"),
      scene(manyBoxes(10000)),
      shape(R"({"type": "cylinder", "radius": 0.2, "height": 0.5, "segments": 1024})"),
  };
  for (size_t i = 0; i < good.size(); ++i) {
    SCOPED_TRACE(good[i]);
    EXPECT_NO_THROW(readScene(write("good" + std::to_string(i), good[i])));
  }
}

TEST_F(SceneErrors, MissingFileIsBadInput) {
  const std::string path = (dir_ / "does_not_exist.json").string();
  try {
    readScene(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    expectNames(e.what(), path, "", "", "");
  }
}

TEST_F(SceneErrors, ControlCharactersInIdsDoNotBreakTheLine) {
  // "a\nb" is a legal JSON string; the message must still be one line.
  const std::string path = write("newline_id", scene(box("a\\nb", R"({"type": "box", "size": [1, 1, 0]})")));
  try {
    readScene(path);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find("shape.size"), std::string::npos) << message;
  }
  const json duplicate = json::parse(scene(box("x\\ny") + ", " + box("x\\ny")));
  try {
    parseScene(duplicate, "dup\nname");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
  const json unknown = json::parse(shape(R"({"type": "box\nround"})"));
  try {
    parseScene(unknown, "unknown");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("shape.type"), std::string::npos) << e.what();
  }
}

TEST_F(SceneErrors, NonFiniteNumbersBuiltInCodeAreRejected) {
  // parseScene also takes JSON built in code, which can hold NaN and infinity.
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* pointer;
    double value;
    std::string object, field;
  };
  for (const Case& c : {Case{"/objects/0/pose/position/1", nan, "B1", "pose.position[1]"},
                        Case{"/objects/0/shape/size/0", inf, "B1", "shape.size[0]"},
                        Case{"/objects/0/mass", -inf, "B1", "mass"},
                        Case{"/objects/0/friction", nan, "B1", "friction"},
                        Case{"/objects/0/pose/orientation/3", nan, "B1", "pose.orientation[3]"},
                        Case{"/objects/0/notes", nan, "B1", "notes"},  // unknown: would be written as null
                        Case{"/up/2", inf, "", "up[2]"},
                        Case{"/defaults/friction", nan, "", "defaults.friction"}}) {
    SCOPED_TRACE(c.pointer);
    json j = json::parse(pose(R"({"position": [0, 0, 0], "orientation": [0, 0, 0, 1]})"));
    j["up"] = {0, 0, 1};
    j["defaults"] = {{"friction", 0.5}};
    j[json::json_pointer(c.pointer)] = c.value;
    try {
      parseScene(j, "built");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      expectNames(e.what(), "built", c.object, c.field, "finite");
    }
  }
}

}  // namespace
}  // namespace unpile
