#include <unpile/contacts/contacts.hpp>
#include <unpile/geometry/broadphase.hpp>
#include <unpile/geometry/sat.hpp>

#include "convex2d.hpp"

#include <algorithm>

namespace unpile {

using contacts_detail::Vec2List;

namespace {

// In-plane tolerance of the 2D intersection (m): far below any contact size
// that matters, far above rounding.
constexpr double kPlanarEps = 1e-7;

std::pair<Vec3, Vec3> planeBasis(const Vec3& n) {
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 t1 = n.cross(helper).normalized();
  return {t1, n.cross(t1)};
}

// The hull's vertices within `tolerance` of its extreme plane along `direction`,
// projected into the contact plane's 2D frame.
Vec2List feature(const ConvexPolyhedron& hull, const Isometry3& X_W, const Vec3& direction, double tolerance,
                 const Vec3& t1, const Vec3& t2, double& extreme) {
  extreme = -std::numeric_limits<double>::infinity();
  Vec3List world;
  world.reserve(hull.vertices().size());
  for (const Vec3& v : hull.vertices()) {
    world.push_back(X_W * v);
    extreme = std::max(extreme, direction.dot(world.back()));
  }
  Vec2List points;
  for (const Vec3& p : world)
    if (direction.dot(p) >= extreme - tolerance) points.emplace_back(t1.dot(p), t2.dot(p));
  return contacts_detail::convexHull(points, kPlanarEps);
}

int dimension(const Vec2List& set) { return std::min<int>(static_cast<int>(set.size()) - 1, 2); }

// A fixed order of the two posed hulls (world vertices, lexicographically). At
// an exact touch several separating axes tie and SAT keeps the first, which
// depends on the order it is asked in; asking always in this order makes the
// contact the same either way (docs/hardening.md).
bool comesFirst(const ConvexPolyhedron& A, const Isometry3& X_WA, const ConvexPolyhedron& B, const Isometry3& X_WB) {
  auto lexicographicLess = [](const Vec3& u, const Vec3& v) {
    return std::lexicographical_compare(u.data(), u.data() + 3, v.data(), v.data() + 3);
  };
  const Vec3List& a = A.vertices();
  const Vec3List& b = B.vertices();
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    const Vec3 u = X_WA * a[k], v = X_WB * b[k];
    if (lexicographicLess(u, v)) return true;
    if (lexicographicLess(v, u)) return false;
  }
  return a.size() <= b.size();
}

std::optional<Contact> orderedContact(const ConvexPolyhedron& A, const Isometry3& X_WA, const ConvexPolyhedron& B,
                                      const Isometry3& X_WB, const ContactOptions& options);

}  // namespace

std::string toString(ContactType type) {
  switch (type) {
    case ContactType::kFaceFace: return "face-face";
    case ContactType::kEdgeFace: return "edge-face";
    case ContactType::kVertexFace: return "vertex-face";
    case ContactType::kEdgeEdge: return "edge-edge";
  }
  return "?";
}

std::optional<Contact> contactBetween(const ConvexPolyhedron& A, const Isometry3& X_WA, const ConvexPolyhedron& B,
                                      const Isometry3& X_WB, const ContactOptions& options) {
  if (comesFirst(A, X_WA, B, X_WB)) return orderedContact(A, X_WA, B, X_WB, options);
  std::optional<Contact> c = orderedContact(B, X_WB, A, X_WA, options);
  if (c) {  // the same contact seen from the other side: counter-clockwise about the reversed normal
    c->normal = -c->normal;
    std::reverse(c->points.begin(), c->points.end());
  }
  return c;
}

namespace {

std::optional<Contact> orderedContact(const ConvexPolyhedron& A, const Isometry3& X_WA, const ConvexPolyhedron& B,
                                      const Isometry3& X_WB, const ContactOptions& options) {
  const Penetration p = penetration(A, X_WA, B, X_WB, SatMode::kAllAxes);
  if (-p.depth > options.touchingGap()) return std::nullopt;  // apart by more than the touching gap
  const Vec3& n = p.normal;  // from B towards A
  const auto [t1, t2] = planeBasis(n);
  // A's side facing B is its minimum along n; B's side facing A its maximum.
  double min_A = 0.0, max_B = 0.0;
  const Vec2List face_A = feature(A, X_WA, -n, options.tolerance, t1, t2, min_A);
  const Vec2List face_B = feature(B, X_WB, n, options.tolerance, t1, t2, max_B);
  min_A = -min_A;
  const Vec2List region = contacts_detail::intersect(face_A, face_B, kPlanarEps);

  Contact c;
  const int dim_A = dimension(face_A), dim_B = dimension(face_B);
  switch (region.size()) {
    case 0: return std::nullopt;
    case 1:
      if (dim_A == 1 && dim_B == 1) c.type = ContactType::kEdgeEdge;
      else if (std::min(dim_A, dim_B) == 0 && std::max(dim_A, dim_B) == 2) c.type = ContactType::kVertexFace;
      else return std::nullopt;  // corners meeting at a point: no stable contact
      break;
    case 2: c.type = ContactType::kEdgeFace; break;
    default: c.type = ContactType::kFaceFace; break;
  }
  c.normal = n;
  c.gap = min_A - max_B;
  const double offset = 0.5 * (min_A + max_B);  // the plane midway between the two sides
  for (const Vec2& q : region) c.points.push_back(offset * n + q.x() * t1 + q.y() * t2);
  return c;
}

// The contacts of every object pair the broadphase offers for which `wanted` holds.
template <typename Wanted>
std::vector<Contact> contactsOfPairs(const Scene& scene, const ContactOptions& options, Wanted wanted) {
  std::vector<Aabb> boxes;
  for (const SceneObject& o : scene.objects) boxes.push_back(o.aabb());
  std::vector<Contact> contacts;
  for (auto [a, b] : overlappingBoxPairs(boxes, 0.5 * options.touchingGap())) {
    if (scene.objects[a].is_static && scene.objects[b].is_static) continue;
    if (!wanted(a, b)) continue;
    if (scene.objects[a].is_static) std::swap(a, b);  // the movable one is `a`, as in docs/format.md's example
    const SceneObject& A = scene.objects[a];
    const SceneObject& B = scene.objects[b];
    for (const ShapePart& pa : A.shape.parts())
      for (const ShapePart& pb : B.shape.parts())
        if (auto c = contactBetween(pa.hull, A.X_WO * pa.X_OP, pb.hull, B.X_WO * pb.X_OP, options)) {
          c->a = a;
          c->b = b;
          c->a_id = A.id;
          c->b_id = B.id;
          contacts.push_back(std::move(*c));
        }
  }
  return contacts;
}

}  // namespace

std::vector<Contact> findContacts(const Scene& scene, const ContactOptions& options) {
  return contactsOfPairs(scene, options, [](int, int) { return true; });
}

std::vector<Contact> findContactsOf(const Scene& scene, const std::vector<char>& of, const ContactOptions& options) {
  return contactsOfPairs(scene, options, [&](int a, int b) { return of[a] || of[b]; });
}

}  // namespace unpile
