#include <unpile/geometry/inertia.hpp>

namespace unpile {

Mat3 unitDensityInertia(const ConvexPolyhedron& hull) {
  Mat3 canonical;  // covariance of the tetrahedron (0, e1, e2, e3), times 120
  canonical << 2, 1, 1, 1, 2, 1, 1, 1, 2;
  Mat3 covariance = Mat3::Zero();
  const Vec3& c = hull.centroid();
  for (const Face& face : hull.faces())
    for (std::size_t k = 1; k + 1 < face.vertices.size(); ++k) {
      Mat3 A;
      A << hull.vertices()[face.vertices[0]] - c, hull.vertices()[face.vertices[k]] - c,
          hull.vertices()[face.vertices[k + 1]] - c;
      covariance += A.determinant() / 120.0 * A * canonical * A.transpose();
    }
  return covariance.trace() * Mat3::Identity() - covariance;
}

Mat3 shapeInertia(const Shape& shape, double mass) {
  const double density = mass / shape.volume();
  Mat3 inertia = Mat3::Zero();
  for (const ShapePart& part : shape.parts()) {
    const Mat3 R = part.X_OP.linear();
    const Vec3 d = part.X_OP * part.hull.centroid() - shape.centroid();
    const double m = density * part.hull.volume();
    inertia += density * R * unitDensityInertia(part.hull) * R.transpose() +
               m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());  // parallel axes
  }
  return inertia;
}

}  // namespace unpile
