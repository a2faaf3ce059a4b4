#include <unpile/geometry/polyhedron.hpp>
#include <unpile/geometry/tolerances.hpp>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cstdio>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <numbers>
#include <limits>
#include <stdexcept>

namespace unpile {


void addDistinctAxis(Vec3List& axes, const Vec3& axis) {
  for (const Vec3& a : axes)
    if (a.cross(axis).norm() < kParallelAxisSine) return;
  axes.push_back(axis);
}

namespace {

// addDistinctAxis in linear time, for hulls of many faces (a hull of 1e5 points
// has 2e5 facets, and a scan per axis would take hours): the axes kept are
// hashed on a grid of cells over the unit directions, and a new axis is
// compared with those in the cells that its neighbourhood of radius
// kParallelAxisSine meets, around it and around its opposite (usually one
// cell each). The same axes in the same order as the scan.
class DistinctAxes {
 public:
  explicit DistinctAxes(Vec3List& axes) : axes_(axes) {
    for (int i = 0; i < static_cast<int>(axes_.size()); ++i) cells_[cell(axes_[i])].push_back(i);
  }
  void add(const Vec3& axis) {
    constexpr double kReach = 1.01 * kParallelAxisSine;  // a unit axis within the sine lies within this distance
    for (const Vec3& direction : {axis, Vec3(-axis)}) {
      const Cell lo = cell(direction - Vec3::Constant(kReach)), hi = cell(direction + Vec3::Constant(kReach));
      for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
        for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
          for (std::int64_t z = lo[2]; z <= hi[2]; ++z) {
            const auto it = cells_.find({x, y, z});
            if (it == cells_.end()) continue;
            for (int i : it->second)
              if (axes_[i].cross(axis).norm() < kParallelAxisSine) return;
          }
    }
    cells_[cell(axis)].push_back(static_cast<int>(axes_.size()));
    axes_.push_back(axis);
  }

 private:
  using Cell = std::array<std::int64_t, 3>;
  struct CellHash {
    std::size_t operator()(const Cell& c) const {
      return std::hash<std::int64_t>()(c[0] * 73856093 ^ c[1] * 19349663 ^ c[2] * 83492791);
    }
  };
  static Cell cell(const Vec3& d) {
    constexpr double kWidth = 4.0 * kParallelAxisSine;
    return {static_cast<std::int64_t>(std::floor(d.x() / kWidth)), static_cast<std::int64_t>(std::floor(d.y() / kWidth)),
            static_cast<std::int64_t>(std::floor(d.z() / kWidth))};
  }
  Vec3List& axes_;
  std::unordered_map<Cell, std::vector<int>, CellHash> cells_;
};

// The facets of the convex hull as lists of input point indices (qhull's
// reentrant C API; its default options merge coplanar facets, so a box comes
// out as 6 quads). Empty when the points span no volume.
struct HullFacet {
  Vec3 normal;               // outward, as qhull computed it
  std::vector<int> points;   // input point indices, unordered
};

std::vector<HullFacet> hullFacets(const Vec3List& points) {
  std::vector<double> coords;
  coords.reserve(points.size() * 3);
  for (const Vec3& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});

  std::vector<HullFacet> facets;
  qhT qh_storage;
  qhT* qh = &qh_storage;
  FILE* quiet = std::fopen("/dev/null", "w");  // qhull reports its own errors to this stream
  qh_zero(qh, quiet);
  char options[] = "qhull";
  const int status = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, options, nullptr, quiet);
  if (status == 0) {
    facetT* facet;
    vertexT *vertex, **vertexp;
    FORALLfacets {
      HullFacet& f = facets.emplace_back();
      f.normal = Vec3(facet->normal[0], facet->normal[1], facet->normal[2]);
      FOREACHvertex_(facet->vertices) f.points.push_back(qh_pointid(qh, vertex->point));
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (quiet) std::fclose(quiet);
  return facets;
}

}  // namespace

ConvexPolyhedron ConvexPolyhedron::hull(const Vec3List& points) {
  if (points.size() < 4) throw std::invalid_argument("fewer than 4 vertices");
  const std::vector<HullFacet> facets = hullFacets(points);
  if (facets.empty()) throw std::invalid_argument("vertices are coplanar or degenerate (no volume)");

  ConvexPolyhedron poly;
  std::map<int, int> new_index;  // input point index -> our vertex index
  for (const HullFacet& facet : facets) {
    Face face;
    face.normal = facet.normal;
    Vec3 centre = Vec3::Zero();
    for (const int id : facet.points) {
      auto [it, inserted] = new_index.try_emplace(id, static_cast<int>(poly.vertices_.size()));
      if (inserted) poly.vertices_.push_back(points[id]);
      face.vertices.push_back(it->second);
      centre += points[id];
    }
    centre /= static_cast<double>(face.vertices.size());
    // Order the polygon counter-clockwise about the outward normal.
    const Vec3 u = (poly.vertices_[face.vertices[0]] - centre).normalized();
    const Vec3 w = face.normal.cross(u);
    std::sort(face.vertices.begin(), face.vertices.end(), [&](int a, int b) {
      const Vec3 da = poly.vertices_[a] - centre, db = poly.vertices_[b] - centre;
      return std::atan2(da.dot(w), da.dot(u)) < std::atan2(db.dot(w), db.dot(u));
    });
    // Newell's normal of the ordered polygon: exact for a planar face, unlike
    // the hyperplane qhull averaged while merging coplanar facets.
    Vec3 newell = Vec3::Zero();
    for (size_t i = 0; i < face.vertices.size(); ++i)
      newell += poly.vertices_[face.vertices[i]].cross(poly.vertices_[face.vertices[(i + 1) % face.vertices.size()]]);
    face.normal = newell.normalized();
    face.offset = -std::numeric_limits<double>::infinity();
    for (int v : face.vertices) face.offset = std::max(face.offset, face.normal.dot(poly.vertices_[v]));
    poly.faces_.push_back(std::move(face));
  }
  poly.finish();
  if (poly.volume_ <= 0.0) throw std::invalid_argument("vertices span no volume");
  return poly;
}

ConvexPolyhedron ConvexPolyhedron::box(const Vec3& size) {
  const Vec3 h = 0.5 * size;
  Vec3List corners;
  for (int i = 0; i < 8; ++i)
    corners.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  ConvexPolyhedron poly = hull(corners);
  poly.box_half_extents_ = h;
  return poly;
}

namespace {
Vec3List ring(double radius, double z, int segments) {
  Vec3List points;
  for (int k = 0; k < segments; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / segments;
    points.emplace_back(radius * std::cos(angle), radius * std::sin(angle), z);
  }
  return points;
}
}  // namespace

ConvexPolyhedron ConvexPolyhedron::cylinder(double radius, double height, int segments) {
  Vec3List points = ring(radius, -0.5 * height, segments);
  const Vec3List top = ring(radius, 0.5 * height, segments);
  points.insert(points.end(), top.begin(), top.end());
  return hull(points);
}

ConvexPolyhedron ConvexPolyhedron::barrel(double radius, double radius_mid, double height, int segments) {
  Vec3List points = ring(radius, -0.5 * height, segments);
  for (const Vec3List& r : {ring(radius_mid, 0.0, segments), ring(radius, 0.5 * height, segments)})
    points.insert(points.end(), r.begin(), r.end());
  return hull(points);
}

void ConvexPolyhedron::finish() {
  std::map<std::pair<int, int>, int> edge_index;  // (a < b) -> index into edges_
  DistinctAxes face_axes(face_axes_), edge_directions(edge_directions_);
  vertex_edges_.assign(vertices_.size(), {});
  face_edges_.assign(faces_.size(), {});
  for (int face = 0; face < static_cast<int>(faces_.size()); ++face) {
    const Face& f = faces_[face];
    face_axes.add(f.normal);
    for (size_t i = 0; i < f.vertices.size(); ++i) {
      const int from = f.vertices[i], to = f.vertices[(i + 1) % f.vertices.size()];
      const auto [a, b] = std::minmax(from, to);
      const auto [it, inserted] = edge_index.emplace(std::make_pair(a, b), static_cast<int>(edges_.size()));
      face_edges_[face].push_back(it->second);
      if (!inserted) {  // the edge's second face: now its arc is known
        EdgeArc& arc = edge_arcs_[it->second];
        arc.face2 = face;
        // 1 + n1.n2 rounds to zero or below on a sliver (faces back to back):
        // the secant is then unbounded, never NaN.
        arc.half_angle_secant = std::sqrt(2.0 / std::max(1.0 + faces_[arc.face1].normal.dot(f.normal), 0.0));
        largest_half_angle_secant_ = std::max(largest_half_angle_secant_, arc.half_angle_secant);
        continue;
      }
      vertex_edges_[a].push_back(it->second);
      vertex_edges_[b].push_back(it->second);
      edges_.emplace_back(a, b);
      // n1 x n2 points along the edge as face1 (counter-clockwise) runs it.
      // Taken from the edge itself: the cross product of the normals is
      // rounding noise when they are nearly opposite (a sliver).
      edge_arcs_.push_back({face, -1, (vertices_[to] - vertices_[from]).normalized(), 1.0});
      edge_directions.add((vertices_[b] - vertices_[a]).normalized());
    }
  }
  neighbour_start_.assign(1, 0);
  for (int v = 0; v < static_cast<int>(vertices_.size()); ++v) {
    for (const int e : vertex_edges_[v]) neighbour_list_.push_back(edges_[e].first == v ? edges_[e].second : edges_[e].first);
    neighbour_start_.push_back(static_cast<int>(neighbour_list_.size()));
  }
  // Volume and centroid from a fan of tetrahedra about an interior point.
  Vec3 origin = Vec3::Zero();
  for (const Vec3& v : vertices_) origin += v;
  origin /= static_cast<double>(vertices_.size());
  Vec3 moment = Vec3::Zero();
  for (const Face& f : faces_) {
    const Vec3& p0 = vertices_[f.vertices[0]];
    for (size_t i = 1; i + 1 < f.vertices.size(); ++i) {
      const Vec3& p1 = vertices_[f.vertices[i]];
      const Vec3& p2 = vertices_[f.vertices[i + 1]];
      const double v = (p0 - origin).dot((p1 - origin).cross(p2 - origin)) / 6.0;
      volume_ += v;
      moment += v * (origin + p0 + p1 + p2) / 4.0;
    }
  }
  centroid_ = volume_ > 0.0 ? Vec3(moment / volume_) : origin;
  inner_radius_ = kInfinity;
  for (const Face& f : faces_) inner_radius_ = std::min(inner_radius_, f.offset - f.normal.dot(centroid_));
  for (const Vec3& v : vertices_) aabb_.extend(v);
  if (static_cast<int>(vertices_.size()) > kSupportScanLimit) buildSupportTable();
}

namespace {
// Cells per edge of a face of the direction cube: cells of about 90/8 degrees,
// near the 10 degree spacing of a 36-gon's vertices.
constexpr int kCubeCells = 8;

// The cube-map cell of a direction: its dominant axis and sign pick the face
// of the cube, the other two components (scaled onto the face) the cell.
// Free of branches (the axis is data, not a pattern a predictor can learn);
// the clamps send a zero or non-finite direction (NaN) to a valid cell.
int cubeCell(const Vec3& d) {
  const Vec3 a = d.cwiseAbs();
  int k = a.x() >= a.y() ? 0 : 1;
  k = a[k] >= a.z() ? k : 2;
  const double scale = 0.5 * kCubeCells / a[k];  // [-a_k, a_k] onto [0, kCubeCells]
  auto cell = [&](double x) {
    return static_cast<int>(std::max(0.0, std::min((x + a[k]) * scale, kCubeCells - 0.5)));
  };
  return ((2 * k + (d[k] < 0.0 ? 1 : 0)) * kCubeCells + cell(d[(k + 1) % 3])) * kCubeCells + cell(d[(k + 2) % 3]);
}

int scanSupport(const Vec3List& vertices, const Vec3& direction) {
  int best = 0;
  double best_value = direction.dot(vertices[0]);
  for (int i = 1; i < static_cast<int>(vertices.size()); ++i) {
    const double value = direction.dot(vertices[i]);
    best = value > best_value ? i : best;
    best_value = std::max(value, best_value);
  }
  return best;
}
}  // namespace

void ConvexPolyhedron::buildSupportTable() {
  support_table_.assign(6 * kCubeCells * kCubeCells, 0);
  for (int face = 0; face < 6; ++face)
    for (int i = 0; i < kCubeCells; ++i)
      for (int j = 0; j < kCubeCells; ++j) {
        const int k = face / 2;
        Vec3 centre;
        centre[k] = face % 2 == 0 ? 1.0 : -1.0;
        centre[(k + 1) % 3] = -1.0 + (2.0 * i + 1.0) / kCubeCells;
        centre[(k + 2) % 3] = -1.0 + (2.0 * j + 1.0) / kCubeCells;
        support_table_[cubeCell(centre)] = scanSupport(vertices_, centre);
      }
}

int ConvexPolyhedron::supportStart(const Vec3& direction) const {
  return support_table_.empty() ? 0 : support_table_[cubeCell(direction)];
}

// Moves to the best neighbour with conditional moves, so that a climb costs
// one mispredicted branch, not one per neighbour compared.
int ConvexPolyhedron::support(const Vec3& direction, int hint) const {
  if (support_table_.empty()) return scanSupport(vertices_, direction);
  int current = hint >= 0 ? hint : supportStart(direction);
  double value = direction.dot(vertices_[current]);
  for (;;) {
    int next = current;
    double next_value = value;
    for (const int k : neighbours(current)) {
      const double v = direction.dot(vertices_[k]);
      next = v > next_value ? k : next;
      next_value = std::max(v, next_value);
    }
    if (next == current) return current;
    current = next;
    value = next_value;
  }
}

Aabb ConvexPolyhedron::aabb(const Isometry3& X_WP) const {
  // Exact for the posed hull: the support along each world axis.
  const Mat3& R = X_WP.linear();
  Aabb box;
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 d = R.row(axis).transpose();
    box.max[axis] = d.dot(vertices_[support(d)]) + X_WP.translation()[axis];
    box.min[axis] = d.dot(vertices_[support(-d)]) + X_WP.translation()[axis];
  }
  return box;
}

}  // namespace unpile
