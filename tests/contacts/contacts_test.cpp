// Contact point-sets between posed convex shapes (thesis §5.2.1, Algorithm 5.1).
// Every expected region below is worked out by hand from the scene geometry.
#include <unpile/contacts/contacts.hpp>
#include <unpile/io/scene_io.hpp>

#include <gtest/gtest.h>

#include "../common/ids.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace unpile {
namespace {

using std::numbers::pi;

using nlohmann::json;
constexpr double kTol = 1e-9;

json quatJson(const Quat& q) { return json::array({q.x(), q.y(), q.z(), q.w()}); }

json floorJson() {
  return {{"id", "floor"}, {"static", true}, {"shape", {{"type", "box"}, {"size", {4, 4, 0.1}}}},
          {"pose", {{"position", {0, 0, -0.05}}}}};
}

json objectJson(const std::string& id, const json& shape, const Vec3& p, const Quat& q = Quat::Identity()) {
  return {{"id", id}, {"shape", shape}, {"pose", {{"position", {p.x(), p.y(), p.z()}}, {"orientation", quatJson(q)}}}};
}

json boxShape(double x, double y, double z) { return {{"type", "box"}, {"size", {x, y, z}}}; }

SceneDocument scene(const json& objects) { return parseScene(json{{"objects", objects}}, "contacts_test"); }

int index(const SceneDocument& doc, const std::string& id) { return *doc.scene.find(id); }

// The contacts between two named objects, in the library's order.
std::vector<Contact> between(const SceneDocument& doc, const std::vector<Contact>& all, const std::string& x,
                             const std::string& y) {
  const int i = index(doc, x), j = index(doc, y);
  std::vector<Contact> result;
  for (const Contact& c : all)
    if ((c.a == i && c.b == j) || (c.a == j && c.b == i)) result.push_back(c);
  return result;
}

// Signed area of a planar polygon about `normal` (positive when CCW about it).
double signedArea(const Vec3List& points, const Vec3& normal) {
  Vec3 sum = Vec3::Zero();
  for (size_t i = 0; i < points.size(); ++i) sum += points[i].cross(points[(i + 1) % points.size()]);
  return 0.5 * sum.dot(normal);
}

double regularPolygonArea(double circumradius, int n) { return 0.5 * n * circumradius * circumradius * std::sin(2 * pi / n); }

bool contains(const Vec3List& points, const Vec3& p, double tol = 1e-7) {
  return std::any_of(points.begin(), points.end(), [&](const Vec3& q) { return (q - p).norm() <= tol; });
}

std::string str(const Vec3List& points) {
  std::string s;
  for (const Vec3& p : points) s += "[" + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "] ";
  return s;
}

// ------------------------------------------------------------------ face-face

// A 0.4 x 0.3 x 0.2 box resting on the floor (top z = 0): its bottom face lies in
// the floor's top face, so the region is the whole footprint, 4 corners, area 0.12.
// The floor is static, so it is `b`; it pushes the box up: normal +z.
TEST(Contacts, BoxOnFloorIsItsFootprint) {
  const SceneDocument doc = scene({floorJson(), objectJson("box", boxShape(0.4, 0.3, 0.2), {0.5, -0.25, 0.1})});
  const std::vector<Contact> contacts = findContacts(doc.scene);
  ASSERT_EQ(contacts.size(), 1u);
  const Contact& c = contacts[0];
  EXPECT_EQ(c.a, index(doc, "box"));
  EXPECT_EQ(c.b, index(doc, "floor"));
  EXPECT_EQ(c.type, ContactType::kFaceFace);
  EXPECT_EQ(toString(c.type), "face-face");
  EXPECT_NEAR((c.normal - Vec3::UnitZ()).norm(), 0.0, kTol);
  EXPECT_NEAR(c.gap, 0.0, kTol);
  ASSERT_EQ(c.points.size(), 4u) << str(c.points);
  for (double x : {0.3, 0.7})
    for (double y : {-0.4, -0.1}) EXPECT_TRUE(contains(c.points, {x, y, 0.0})) << x << " " << y << ": " << str(c.points);
  EXPECT_NEAR(signedArea(c.points, c.normal), 0.12, 1e-9) << "area 0.4 * 0.3, vertices CCW about the normal";
}

// The static floor is always `b`, even when it comes later in the scene.
TEST(Contacts, StaticObjectIsAlwaysB) {
  const SceneDocument doc = scene({objectJson("box", boxShape(0.4, 0.4, 0.2), {0, 0, 0.1}), floorJson()});
  const std::vector<Contact> contacts = findContacts(doc.scene);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].a, 0);
  EXPECT_EQ(contacts[0].b, 1);
  EXPECT_NEAR((contacts[0].normal - Vec3::UnitZ()).norm(), 0.0, kTol);
}

// Two movable boxes: a < b and the normal points from b towards a. Lower L
// (index 1) carries upper U (index 2): U pushes L down, so the normal is -z.
TEST(Contacts, MovablePairIsOrderedByIndexWithNormalFromBToA) {
  const SceneDocument doc = scene({floorJson(), objectJson("L", boxShape(0.4, 0.4, 0.2), {0, 0, 0.1}),
                                   objectJson("U", boxShape(0.2, 0.2, 0.2), {0, 0, 0.3})});
  const std::vector<Contact> contacts = findContacts(doc.scene);
  const std::vector<Contact> lu = between(doc, contacts, "L", "U");
  ASSERT_EQ(lu.size(), 1u);
  EXPECT_EQ(lu[0].a, index(doc, "L"));
  EXPECT_EQ(lu[0].b, index(doc, "U"));
  EXPECT_NEAR((lu[0].normal + Vec3::UnitZ()).norm(), 0.0, kTol);
  EXPECT_NEAR(std::abs(signedArea(lu[0].points, lu[0].normal)), 0.04, 1e-9);
  EXPECT_GT(signedArea(lu[0].points, lu[0].normal), 0.0) << "CCW about the normal";
}

// Two equal squares (side s = 0.4), concentric, the upper yawed by t = 30 deg.
// Each corner of one square sticks out of the other as a right triangle with
// hypotenuse c and legs c cos t, c sin t; by the symmetry swapping the squares
// every side of the octagon is c, so s = c (1 + cos t + sin t), and
// area = s^2 - 4 * (1/2) c^2 sin t cos t = s^2 - c^2 sin 2t.
TEST(Contacts, YawedSquareOnEqualSquareIsTheirOctagon) {
  const double s = 0.4, t = 30.0 * pi / 180.0;
  const Quat yaw(Eigen::AngleAxisd(t, Vec3::UnitZ()));
  const SceneDocument doc = scene({floorJson(), objectJson("low", boxShape(s, s, 0.2), {0, 0, 0.1}),
                                   objectJson("up", boxShape(s, s, 0.2), {0, 0, 0.3}, yaw)});
  const std::vector<Contact> c = between(doc, findContacts(doc.scene), "low", "up");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].type, ContactType::kFaceFace);
  const double side = s / (1 + std::cos(t) + std::sin(t));
  EXPECT_NEAR(std::abs(signedArea(c[0].points, c[0].normal)), s * s - side * side * std::sin(2 * t), 1e-9);
  EXPECT_EQ(c[0].points.size(), 8u) << str(c[0].points);
  for (const Vec3& p : c[0].points) {
    EXPECT_NEAR(p.z(), 0.2, 1e-9);
    const Vec3 q = yaw.inverse() * p;  // in the upper square's frame
    EXPECT_LE(std::max(std::abs(p.x()), std::abs(p.y())), s / 2 + 1e-9);
    EXPECT_LE(std::max(std::abs(q.x()), std::abs(q.y())), s / 2 + 1e-9);
  }
}

// A 0.3 square yawed 30 deg on a 1.0 square: it lies wholly inside (its
// circumradius 0.212 < 0.5), so the region is its own footprint, area 0.09.
TEST(Contacts, YawedSmallBoxOnLargeBoxIsItsFootprint) {
  const Quat yaw(Eigen::AngleAxisd(pi / 6, Vec3::UnitZ()));
  const SceneDocument doc = scene({floorJson(), objectJson("low", boxShape(1.0, 1.0, 0.2), {0, 0, 0.1}),
                                   objectJson("up", boxShape(0.3, 0.3, 0.2), {0.1, 0.05, 0.3}, yaw)});
  const std::vector<Contact> c = between(doc, findContacts(doc.scene), "low", "up");
  ASSERT_EQ(c.size(), 1u);
  ASSERT_EQ(c[0].points.size(), 4u) << str(c[0].points);
  EXPECT_NEAR(std::abs(signedArea(c[0].points, c[0].normal)), 0.09, 1e-9);
  for (double u : {-0.15, 0.15})
    for (double v : {-0.15, 0.15})
      EXPECT_TRUE(contains(c[0].points, Vec3(0.1, 0.05, 0.2) + yaw * Vec3(u, v, 0))) << str(c[0].points);
}

// Upper 0.4 square shifted 0.1 in x over the lower one: x in [-0.1, 0.3] against
// [-0.2, 0.2], so the region is x in [-0.1, 0.2], y in [-0.2, 0.2], area 0.12.
TEST(Contacts, OverhangingBoxGivesClippedRectangle) {
  const SceneDocument doc = scene({floorJson(), objectJson("low", boxShape(0.4, 0.4, 0.2), {0, 0, 0.1}),
                                   objectJson("up", boxShape(0.4, 0.4, 0.2), {0.1, 0, 0.3})});
  const std::vector<Contact> c = between(doc, findContacts(doc.scene), "low", "up");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].type, ContactType::kFaceFace);
  ASSERT_EQ(c[0].points.size(), 4u) << str(c[0].points);
  for (double x : {-0.1, 0.2})
    for (double y : {-0.2, 0.2}) EXPECT_TRUE(contains(c[0].points, {x, y, 0.2})) << str(c[0].points);
  EXPECT_NEAR(std::abs(signedArea(c[0].points, c[0].normal)), 0.12, 1e-9);
}

// ---------------------------------------------------------- edge, vertex, cross

// A 0.4 x 0.2 x 0.2 box rolled 45 deg about x rests on one long edge: the edge is
// 0.1 sqrt(2) below the centre; the next vertices are 0.1 sqrt(2) higher, far
// beyond the tolerance. Region: the whole edge, x in [-0.2, 0.2] at y = 0, z = 0.
TEST(Contacts, BoxOnItsEdgeGivesSegment) {
  const Quat roll(Eigen::AngleAxisd(pi / 4, Vec3::UnitX()));
  const SceneDocument doc = scene({floorJson(), objectJson("box", boxShape(0.4, 0.2, 0.2), {0, 0, 0.1 * std::sqrt(2.0)}, roll)});
  const std::vector<Contact> contacts = findContacts(doc.scene);
  ASSERT_EQ(contacts.size(), 1u);
  const Contact& c = contacts[0];
  EXPECT_EQ(c.type, ContactType::kEdgeFace);
  EXPECT_EQ(toString(c.type), "edge-face");
  EXPECT_NEAR((c.normal - Vec3::UnitZ()).norm(), 0.0, kTol);
  ASSERT_EQ(c.points.size(), 2u) << str(c.points);
  EXPECT_NEAR((c.points[0] - c.points[1]).norm(), 0.4, 1e-9);
  EXPECT_TRUE(contains(c.points, {-0.2, 0, 0})) << str(c.points);
  EXPECT_TRUE(contains(c.points, {0.2, 0, 0})) << str(c.points);
}

// A 0.2 cube with its body diagonal vertical: the lowest vertex is 0.1 sqrt(3)
// straight below the centre; its three neighbours are 0.2/sqrt(3) = 0.115 higher.
TEST(Contacts, CubeOnItsCornerGivesOnePoint) {
  const Quat q = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), Vec3::UnitZ());
  const Vec3 centre(0.3, -0.2, 0.1 * std::sqrt(3.0));
  const SceneDocument doc = scene({floorJson(), objectJson("cube", boxShape(0.2, 0.2, 0.2), centre, q)});
  const std::vector<Contact> contacts = findContacts(doc.scene);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].type, ContactType::kVertexFace);
  EXPECT_EQ(toString(contacts[0].type), "vertex-face");
  EXPECT_NEAR((contacts[0].normal - Vec3::UnitZ()).norm(), 0.0, kTol);
  ASSERT_EQ(contacts[0].points.size(), 1u);
  EXPECT_NEAR((contacts[0].points[0] - Vec3(0.3, -0.2, 0.0)).norm(), 0.0, 1e-9);
}

// Lower box 0.4 x 0.2 x 0.2 rolled 45 deg about x: its top edge runs along x at
// y = 0, z = 0.2 sqrt(2). Upper box 0.2 x 0.4 x 0.2 pitched 45 deg about y, centre
// (0.05, 0.03, 0.3 sqrt(2)): its bottom edge runs along y at x = 0.05, y in
// [-0.17, 0.23], z = 0.2 sqrt(2). The edges cross at (0.05, 0, 0.2 sqrt(2)); the
// separating plane holds both edges: horizontal. Lower is a (index 1), upper is
// b and pushes it down: normal -z.
TEST(Contacts, CrossedEdgesGiveOnePoint) {
  const double h = 0.1 * std::sqrt(2.0);
  const SceneDocument doc =
      scene({floorJson(),
             objectJson("low", boxShape(0.4, 0.2, 0.2), {0, 0, h}, Quat(Eigen::AngleAxisd(pi / 4, Vec3::UnitX()))),
             objectJson("up", boxShape(0.2, 0.4, 0.2), {0.05, 0.03, 3 * h}, Quat(Eigen::AngleAxisd(pi / 4, Vec3::UnitY())))});
  const std::vector<Contact> all = findContacts(doc.scene);
  const std::vector<Contact> c = between(doc, all, "low", "up");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].type, ContactType::kEdgeEdge);
  EXPECT_EQ(toString(c[0].type), "edge-edge");
  EXPECT_EQ(c[0].a, index(doc, "low"));
  EXPECT_NEAR((c[0].normal + Vec3::UnitZ()).norm(), 0.0, 1e-9);
  ASSERT_EQ(c[0].points.size(), 1u);
  EXPECT_NEAR((c[0].points[0] - Vec3(0.05, 0, 2 * h)).norm(), 0.0, 1e-9) << str(c[0].points);
  // The lower box stands on its bottom edge, the upper does not reach the floor.
  ASSERT_EQ(between(doc, all, "low", "floor").size(), 1u);
  EXPECT_EQ(between(doc, all, "low", "floor")[0].type, ContactType::kEdgeFace);
  EXPECT_TRUE(between(doc, all, "up", "floor").empty());
}

// Corner against corner is no stable contact (thesis §5.2.1): two axis-aligned
// cubes meeting only at (0.1, 0.1, 0.2), and two cubes standing on corners,
// one on top of the other, vertex to vertex.
TEST(Contacts, VertexVertexTouchIsIgnored) {
  {
    const SceneDocument doc = scene({floorJson(), objectJson("low", boxShape(0.2, 0.2, 0.2), {0, 0, 0.1}),
                                     objectJson("up", boxShape(0.2, 0.2, 0.2), {0.2, 0.2, 0.3})});
    EXPECT_TRUE(between(doc, findContacts(doc.scene), "low", "up").empty());
  }
  {
    const Quat q = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), Vec3::UnitZ());
    const double d = 0.1 * std::sqrt(3.0);
    const SceneDocument doc = scene({floorJson(), objectJson("low", boxShape(0.2, 0.2, 0.2), {0, 0, d}, q),
                                     objectJson("up", boxShape(0.2, 0.2, 0.2), {0, 0, 3 * d}, q)});
    const std::vector<Contact> all = findContacts(doc.scene);
    EXPECT_TRUE(between(doc, all, "low", "up").empty());
    EXPECT_EQ(between(doc, all, "low", "floor").size(), 1u);
  }
}

// ------------------------------------------------------------------ tolerance

// The default tolerance is 5 mm: a 3 mm gap still counts, 8 mm does not, and a
// 2 mm inter-penetration counts with a negative gap. The points lie midway.
TEST(Contacts, GapsWithinToleranceCount) {
  for (double gap : {0.003, -0.002, 0.008}) {
    SCOPED_TRACE(gap);
    const SceneDocument doc = scene({floorJson(), objectJson("box", boxShape(0.4, 0.4, 0.2), {0, 0, 0.1 + gap})});
    const std::vector<Contact> contacts = findContacts(doc.scene);
    if (gap > 0.005) {
      EXPECT_TRUE(contacts.empty());
      continue;
    }
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_EQ(contacts[0].type, ContactType::kFaceFace);
    EXPECT_NEAR(contacts[0].gap, gap, 1e-9);
    ASSERT_EQ(contacts[0].points.size(), 4u);
    for (const Vec3& p : contacts[0].points) EXPECT_NEAR(p.z(), 0.5 * gap, 1e-9);
    EXPECT_NEAR(signedArea(contacts[0].points, contacts[0].normal), 0.16, 1e-9);
  }
  // A wider tolerance accepts the 8 mm gap.
  const SceneDocument doc = scene({floorJson(), objectJson("box", boxShape(0.4, 0.4, 0.2), {0, 0, 0.108})});
  ContactOptions wide;
  wide.tolerance = 0.01;
  ASSERT_EQ(findContacts(doc.scene, wide).size(), 1u);
  EXPECT_NEAR(findContacts(doc.scene, wide)[0].gap, 0.008, 1e-9);
}

// The contact band widens which pairs touch, not which vertices make a face: a
// 0.4 x 0.3 x 0.2 box pitched 1 deg about y rests on its low bottom edge (x =
// -0.2 before the tilt), the opposite bottom edge 0.4 sin 1 deg = 7.0 mm higher,
// between the 5 mm tolerance and a 10 mm band. Lifted by 0, 3 and 7 mm its
// contact is that edge: 2 points 0.3 apart, midway between the edge and the floor.
TEST(Contacts, BandWidensTheGapButKeepsTheFeatures) {
  const double tilt = pi / 180, half_x = 0.2, half_z = 0.1;
  const Quat pitch(Eigen::AngleAxisd(-tilt, Vec3::UnitY()));  // lowers the x = -0.2 edge
  const double low = half_x * std::sin(tilt) + half_z * std::cos(tilt);  // centre above the low edge
  ContactOptions band;
  band.band = 0.01;
  for (double lift : {0.0, 0.003, 0.007}) {
    SCOPED_TRACE(lift);
    const SceneDocument doc = scene({floorJson(), objectJson("box", boxShape(0.4, 0.3, 0.2), {0, 0, low + lift}, pitch)});
    EXPECT_EQ(findContacts(doc.scene).empty(), lift > 0.005);  // the plain tolerance alone
    const std::vector<Contact> contacts = findContacts(doc.scene, band);
    ASSERT_EQ(contacts.size(), 1u);
    const Contact& c = contacts[0];
    EXPECT_EQ(c.type, ContactType::kEdgeFace);
    EXPECT_NEAR((c.normal - Vec3::UnitZ()).norm(), 0.0, kTol);
    EXPECT_NEAR(c.gap, lift, 1e-9);
    ASSERT_EQ(c.points.size(), 2u) << str(c.points);
    const double x = -half_x * std::cos(tilt) + half_z * std::sin(tilt);  // the low edge's x
    EXPECT_TRUE(contains(c.points, {x, -0.15, 0.5 * lift})) << str(c.points);
    EXPECT_TRUE(contains(c.points, {x, 0.15, 0.5 * lift})) << str(c.points);
  }
  // A wider tolerance, by contrast, takes the far edge into the face.
  ContactOptions wide;
  wide.tolerance = 0.01;
  const SceneDocument doc = scene({floorJson(), objectJson("box", boxShape(0.4, 0.3, 0.2), {0, 0, low}, pitch)});
  ASSERT_EQ(findContacts(doc.scene, wide).size(), 1u);
  EXPECT_EQ(findContacts(doc.scene, wide)[0].type, ContactType::kFaceFace);
}

// ------------------------------------------------------------ round shapes

// A lying 36-gon cylinder (r 0.2, length 0.6) rolled 90 deg about x has its axis
// along y and a vertex line at the bottom (angle 270 deg). The neighbouring lines
// at 260 and 280 deg are r (1 - cos 10 deg) = 3.0 mm up, inside the tolerance, so
// the region may be that line or a band up to 2 r sin 10 deg = 69 mm wide; it
// spans the full length and is centred under the axis.
TEST(Contacts, LyingCylinderTouchesAlongItsLength) {
  const double r = 0.2;
  const json cyl = {{"type", "cylinder"}, {"radius", r}, {"height", 0.6}};
  const SceneDocument doc = scene({floorJson(), objectJson("cyl", cyl, {0.1, 0.2, r}, Quat(Eigen::AngleAxisd(pi / 2, Vec3::UnitX())))});
  const std::vector<Contact> contacts = findContacts(doc.scene);
  ASSERT_EQ(contacts.size(), 1u);
  const Contact& c = contacts[0];
  EXPECT_TRUE(c.type == ContactType::kEdgeFace || c.type == ContactType::kFaceFace) << toString(c.type);
  ASSERT_GE(c.points.size(), 2u);
  double y_lo = 1e9, y_hi = -1e9, x_lo = 1e9, x_hi = -1e9;
  for (const Vec3& p : c.points) {
    EXPECT_NEAR(p.z(), 0.0, 1e-9);
    y_lo = std::min(y_lo, p.y()), y_hi = std::max(y_hi, p.y());
    x_lo = std::min(x_lo, p.x()), x_hi = std::max(x_hi, p.x());
  }
  EXPECT_NEAR(y_lo, 0.2 - 0.3, 1e-9);
  EXPECT_NEAR(y_hi, 0.2 + 0.3, 1e-9);
  EXPECT_LE(x_hi - x_lo, 2 * r * std::sin(pi / 18) + 1e-9);
  EXPECT_NEAR(0.5 * (x_lo + x_hi), 0.1, 1e-9);
}

// Turned 5 deg about its own axis, the lying cylinder has a facet at the bottom
// (between the lines at 265 and 275 deg), r cos 5 deg below the axis; the next
// lines are r (cos 5 - cos 15 deg) = 6.1 mm up, outside the tolerance. Region:
// the facet, 0.6 long and 2 r sin 5 deg wide.
TEST(Contacts, LyingCylinderOnAFacetGivesRectangle) {
  const double r = 0.2;
  const json cyl = {{"type", "cylinder"}, {"radius", r}, {"height", 0.6}};
  const Quat q = Quat(Eigen::AngleAxisd(pi / 2, Vec3::UnitX())) * Quat(Eigen::AngleAxisd(pi / 36, Vec3::UnitZ()));
  const SceneDocument doc = scene({floorJson(), objectJson("cyl", cyl, {0, 0, r * std::cos(pi / 36)}, q)});
  const std::vector<Contact> contacts = findContacts(doc.scene);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].type, ContactType::kFaceFace);
  ASSERT_EQ(contacts[0].points.size(), 4u) << str(contacts[0].points);
  EXPECT_NEAR(std::abs(signedArea(contacts[0].points, contacts[0].normal)), 0.6 * 2 * r * std::sin(pi / 36), 1e-9);
}

// A standing cylinder's bottom cap is the regular 36-gon of circumradius r.
TEST(Contacts, StandingCylinderGivesItsCapPolygon) {
  const double r = 0.2;
  const json cyl = {{"type", "cylinder"}, {"radius", r}, {"height", 0.5}};
  const SceneDocument doc = scene({floorJson(), objectJson("cyl", cyl, {0.3, 0.1, 0.25})});
  const std::vector<Contact> contacts = findContacts(doc.scene);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].type, ContactType::kFaceFace);
  EXPECT_EQ(contacts[0].points.size(), 36u);
  EXPECT_NEAR(signedArea(contacts[0].points, contacts[0].normal), regularPolygonArea(r, 36), 1e-9);
  for (const Vec3& p : contacts[0].points) EXPECT_NEAR((p - Vec3(0.3, 0.1, 0)).norm(), r, 1e-9);
}

// A standing barrel touches with its end (radius 0.15), not its bulge (0.2):
// the mid ring is 0.25 m up.
TEST(Contacts, StandingBarrelGivesItsEndPolygon) {
  const json barrel = {{"type", "barrel"}, {"radius", 0.15}, {"radius_mid", 0.2}, {"height", 0.5}};
  const SceneDocument doc = scene({floorJson(), objectJson("barrel", barrel, {0, 0, 0.25})});
  const std::vector<Contact> contacts = findContacts(doc.scene);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].type, ContactType::kFaceFace);
  EXPECT_EQ(contacts[0].points.size(), 36u);
  EXPECT_NEAR(signedArea(contacts[0].points, contacts[0].normal), regularPolygonArea(0.15, 36), 1e-9);
}

// A lying barrel (r 0.15, bulge 0.2, height 0.6, axis along y) touches with its
// bulge only: the ends are 5 cm up. The mid ring's lines at 260/280 deg are 3 mm
// up, so the region is a short segment across the axis in the mid plane, at most
// 2 * 0.2 sin 10 deg long, centred under the centre.
TEST(Contacts, LyingBarrelTouchesWithItsBulge) {
  const json barrel = {{"type", "barrel"}, {"radius", 0.15}, {"radius_mid", 0.2}, {"height", 0.6}};
  const SceneDocument doc = scene({floorJson(), objectJson("barrel", barrel, {0, 0.3, 0.2}, Quat(Eigen::AngleAxisd(pi / 2, Vec3::UnitX())))});
  const std::vector<Contact> contacts = findContacts(doc.scene);
  ASSERT_EQ(contacts.size(), 1u);
  ASSERT_FALSE(contacts[0].points.empty());
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : contacts[0].points) {
    EXPECT_NEAR(p.z(), 0.0, 1e-9);
    EXPECT_NEAR(p.y(), 0.3, 1e-9) << "in the mid plane";
    EXPECT_LE(std::abs(p.x()), 0.2 * std::sin(pi / 18) + 1e-9);
    mean += p / static_cast<double>(contacts[0].points.size());
  }
  EXPECT_NEAR(mean.x(), 0.0, 1e-9);
}

// ------------------------------------------------------------------ compounds

// A table: two legs 0.1 x 0.1 x 0.3 at x = +-0.2 and a top 0.5 x 0.1 x 0.1 on them,
// one rigid object. On the floor it has one contact per leg (the top is 0.3 m up),
// each the leg's 0.01 m^2 footprint; a box on the top touches the top part only.
TEST(Contacts, CompoundGivesOneContactPerTouchingPart) {
  const json table = {{"type", "compound"},
                      {"parts",
                       {{{"type", "box"}, {"size", {0.1, 0.1, 0.3}}, {"pose", {{"position", {-0.2, 0, 0}}}}},
                        {{"type", "box"}, {"size", {0.1, 0.1, 0.3}}, {"pose", {{"position", {0.2, 0, 0}}}}},
                        {{"type", "box"}, {"size", {0.5, 0.1, 0.1}}, {"pose", {{"position", {0, 0, 0.2}}}}}}}};
  const SceneDocument doc = scene({floorJson(), objectJson("table", table, {0, 0, 0.15}),
                                   objectJson("box", boxShape(0.1, 0.1, 0.1), {0, 0, 0.45})});
  const std::vector<Contact> all = findContacts(doc.scene);
  const std::vector<Contact> legs = between(doc, all, "table", "floor");
  ASSERT_EQ(legs.size(), 2u);
  std::vector<double> xs;
  for (const Contact& c : legs) {
    EXPECT_EQ(c.a, index(doc, "table"));
    EXPECT_EQ(c.type, ContactType::kFaceFace);
    EXPECT_NEAR(signedArea(c.points, c.normal), 0.01, 1e-9);
    Vec3 mean = Vec3::Zero();
    for (const Vec3& p : c.points) mean += p / static_cast<double>(c.points.size());
    xs.push_back(mean.x());
  }
  std::sort(xs.begin(), xs.end());
  EXPECT_NEAR(xs[0], -0.2, 1e-9);
  EXPECT_NEAR(xs[1], 0.2, 1e-9);
  const std::vector<Contact> top = between(doc, all, "table", "box");
  ASSERT_EQ(top.size(), 1u);
  EXPECT_NEAR(std::abs(signedArea(top[0].points, top[0].normal)), 0.01, 1e-9);
  EXPECT_TRUE(between(doc, all, "box", "floor").empty());
}

// Two legs of one compound standing on one box: two contacts for that one pair.
TEST(Contacts, CompoundOnABoxGivesTwoContactsForOnePair) {
  const json stool = {{"type", "compound"},
                      {"parts",
                       {{{"type", "box"}, {"size", {0.1, 0.1, 0.2}}, {"pose", {{"position", {-0.15, 0, 0}}}}},
                        {{"type", "box"}, {"size", {0.1, 0.1, 0.2}}, {"pose", {{"position", {0.15, 0, 0}}}}}}}};
  const SceneDocument doc = scene({floorJson(), objectJson("base", boxShape(0.6, 0.4, 0.2), {0, 0, 0.1}),
                                   objectJson("stool", stool, {0, 0, 0.3})});
  EXPECT_EQ(between(doc, findContacts(doc.scene), "base", "stool").size(), 2u);
}

// ------------------------------------------------------------------ misc

// Static objects touching each other give no contact: they never move.
TEST(Contacts, StaticPairsAreSkipped) {
  json wall = floorJson();
  wall["id"] = "wall";
  wall["shape"]["size"] = {0.1, 4, 1};
  wall["pose"]["position"] = {2.05, 0, 0.5};
  const SceneDocument doc = scene({floorJson(), wall});
  EXPECT_TRUE(findContacts(doc.scene).empty());
}

// The same scene gives the same contacts, in the same order.
TEST(Contacts, AreDeterministic) {
  const SceneDocument doc = readScene(std::string(UNPILE_TEST_DATA) + "/analysis/groove.json");
  const std::vector<Contact> first = findContacts(doc.scene);
  ASSERT_FALSE(first.empty());
  for (int k = 0; k < 3; ++k) {
    const std::vector<Contact> again = findContacts(doc.scene);
    ASSERT_EQ(again.size(), first.size());
    for (size_t i = 0; i < first.size(); ++i) {
      EXPECT_EQ(again[i].a, first[i].a);
      EXPECT_EQ(again[i].b, first[i].b);
      EXPECT_EQ(again[i].type, first[i].type);
      ASSERT_EQ(again[i].points.size(), first[i].points.size());
      for (size_t j = 0; j < first[i].points.size(); ++j) EXPECT_EQ(again[i].points[j], first[i].points[j]);
    }
  }
}

// The groove scene: C3's facets lie flush on C1's and C2's, 0.6 x 2 r sin 5 deg
// rectangles whose planes are tilted 35 deg (normals 55 deg above horizontal).
TEST(Contacts, CylinderInGrooveTouchesBothFlush) {
  const SceneDocument doc = readScene(std::string(UNPILE_TEST_DATA) + "/analysis/groove.json");
  const std::vector<Contact> all = findContacts(doc.scene);
  for (const char* low : {"C1", "C2"}) {
    SCOPED_TRACE(low);
    const std::vector<Contact> c = between(doc, all, low, "C3");
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].type, ContactType::kFaceFace);
    EXPECT_NEAR(std::abs(c[0].normal.z()), std::sin(55 * pi / 180), 1e-9);
    EXPECT_NEAR(std::abs(signedArea(c[0].points, c[0].normal)), 0.6 * 2 * 0.2 * std::sin(pi / 36), 1e-9);
    EXPECT_EQ(between(doc, all, low, "floor").size(), 1u);
  }
  EXPECT_TRUE(between(doc, all, "C1", "C2").empty());
  EXPECT_TRUE(between(doc, all, "C3", "floor").empty());
}

// Contacts name both objects by id, on every analysis scene.
TEST(Contacts, NameTheirObjectsById) {
  size_t checked = 0;
  for (const SceneDocument& doc : test::analysisScenes())
    for (const Contact& c : findContacts(doc.scene)) {
      test::expectId(doc.scene, c.a, c.a_id);
      test::expectId(doc.scene, c.b, c.b_id);
      ++checked;
    }
  EXPECT_GT(checked, 20u);
}

}  // namespace
}  // namespace unpile
