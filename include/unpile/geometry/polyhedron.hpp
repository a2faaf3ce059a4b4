#pragma once
// A convex polyhedron in its own (object) frame: vertices, faces with outward
// normals, edges with their Gauss-map arcs (what the separating axis test,
// thesis §4.1.1, needs), the distinct edge directions and face axes, and mass
// properties. Built once per shape and posed cheaply with an Isometry3; nothing
// here is ever re-computed per pose.
#include <unpile/core/types.hpp>

#include <array>
#include <limits>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace unpile {

struct Face {
  Vec3 normal;               // outward unit normal
  double offset = 0.0;       // normal . x = offset on the face plane
  std::vector<int> vertices; // counter-clockwise seen from outside
};

// An edge's image on the Gauss map: the great-circle arc between the outward
// normals of its two faces, i.e. the directions in which the edge is a support
// feature. Two edges span a facet of a Minkowski difference exactly when their
// arcs cross (Gregorius, "The Separating Axis Test between Convex Polyhedra",
// GDC 2013).
struct EdgeArc {
  int face1 = -1, face2 = -1;  // the two adjacent faces: the arc runs from face1's normal to face2's
  Vec3 axis;                   // unit normal1 x normal2: along the edge
  // 1 / cos(half the arc's angle): a unit u on the arc is (l n1 + (1 - l) n2) / s
  // with l in [0, 1] and s >= cos(half the angle), so u.w >= min(n1.w, n2.w) * this
  // when that minimum is negative (and >= it otherwise).
  double half_angle_secant = 1.0;
};

struct Aabb {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());
  void extend(const Vec3& p) { min = min.cwiseMin(p); max = max.cwiseMax(p); }
  void extend(const Aabb& b) { min = min.cwiseMin(b.min); max = max.cwiseMax(b.max); }
  bool overlaps(const Aabb& b, double margin = 0.0) const {
    return (min.array() <= b.max.array() + margin).all() && (b.min.array() <= max.array() + margin).all();
  }
};

class ConvexPolyhedron {
 public:
  // Convex hull of the points (qhull); coplanar facets are merged into polygons.
  // Throws std::invalid_argument when the points span no volume.
  static ConvexPolyhedron hull(const Vec3List& points);
  // size = full extents, centred on the origin.
  static ConvexPolyhedron box(const Vec3& size);
  // Axis along local z, centred on the origin; vertices at angles 2*pi*k/segments.
  static ConvexPolyhedron cylinder(double radius, double height, int segments);
  // Two frustums joined at mid height: end radius `radius`, widest `radius_mid`.
  static ConvexPolyhedron barrel(double radius, double radius_mid, double height, int segments);

  const Vec3List& vertices() const { return vertices_; }
  const std::vector<Face>& faces() const { return faces_; }
  const std::vector<std::pair<int, int>>& edges() const { return edges_; }
  // The vertices joined to vertex v by an edge, in the order of vertexEdges()[v].
  std::span<const int> neighbours(int v) const {
    return {neighbour_list_.data() + neighbour_start_[v], neighbour_list_.data() + neighbour_start_[v + 1]};
  }
  // The Gauss-map arc of each edge, in the order of edges().
  const std::vector<EdgeArc>& edgeArcs() const { return edge_arcs_; }
  // Per vertex, the indices into edges() of its edges.
  const std::vector<std::vector<int>>& vertexEdges() const { return vertex_edges_; }
  // Per face, the indices into edges() of its edges.
  const std::vector<std::vector<int>>& faceEdges() const { return face_edges_; }
  // The largest EdgeArc::half_angle_secant: of the sharpest edge.
  double largestHalfAngleSecant() const { return largest_half_angle_secant_; }
  // Unit directions, one per class of parallel/antiparallel edges (a box has 3).
  const Vec3List& edgeDirections() const { return edge_directions_; }
  // Unit face normals, one per class of parallel/antiparallel faces (a box has 3).
  const Vec3List& faceAxes() const { return face_axes_; }
  const Vec3& centroid() const { return centroid_; }
  // Radius of the largest ball about the centroid inside the hull (its least
  // distance to a face plane): min over the hull of u.x <= u.centroid - innerRadius.
  double innerRadius() const { return inner_radius_; }
  double volume() const { return volume_; }
  const Aabb& localAabb() const { return aabb_; }
  // Half extents when this is an axis-aligned box centred on the origin
  // (enables the 15-axis box-box fast path of the separating axis test).
  const std::optional<Vec3>& boxHalfExtents() const { return box_half_extents_; }

  // Index of a vertex maximising direction . v. Hill-climbs the vertex graph
  // (exact on a convex polytope: a vertex with no better neighbour is a global
  // maximum) from `hint`, or without one from supportStart(direction); small
  // hulls are scanned directly.
  int support(const Vec3& direction, int hint = -1) const;
  // A vertex near the support along `direction`, from a lookup table: the
  // support at the centre of the direction's cell on a cube map of directions,
  // a step or two from the exact one on the hulls that are climbed.
  int supportStart(const Vec3& direction) const;
  // World-frame AABB of the polyhedron posed at X_WP.
  Aabb aabb(const Isometry3& X_WP) const;

 private:
  void buildSupportTable();
  void finish();  // derives edges, adjacency, arcs, support table, axes and mass properties from faces

  Vec3List vertices_;
  std::vector<Face> faces_;
  std::vector<std::pair<int, int>> edges_;
  // All vertices' neighbours in one array, vertex v's from neighbour_start_[v]
  // to neighbour_start_[v + 1]: a climb step reads one contiguous run.
  std::vector<int> neighbour_start_, neighbour_list_;
  std::vector<EdgeArc> edge_arcs_;
  std::vector<std::vector<int>> vertex_edges_;
  std::vector<std::vector<int>> face_edges_;
  double largest_half_angle_secant_ = 1.0;
  std::vector<int> support_table_;  // per cube-map cell; empty for scanned hulls
  Vec3List edge_directions_;
  Vec3List face_axes_;
  Vec3 centroid_ = Vec3::Zero();
  double inner_radius_ = 0.0;
  double volume_ = 0.0;
  Aabb aabb_;
  std::optional<Vec3> box_half_extents_;
};

// Appends `axis` to `axes` unless an (anti)parallel one is already there.
void addDistinctAxis(Vec3List& axes, const Vec3& axis);

}  // namespace unpile
