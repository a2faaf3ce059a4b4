#include "convex2d.hpp"

#include <algorithm>

namespace unpile::contacts_detail {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Signed distance of p from the line through a, b (positive on the left).
double leftOf(const Vec2& a, const Vec2& b, const Vec2& p) { return cross(b - a, p - a) / (b - a).norm(); }

// Sutherland-Hodgman: clip a convex set by the left half-plane of a -> b.
Vec2List clip(const Vec2List& set, const Vec2& a, const Vec2& b, double eps) {
  Vec2List out;
  const size_t n = set.size();
  if (n <= 2) {  // a point or a segment: clip the parameter range
    if (n == 1) {
      if (leftOf(a, b, set[0]) >= -eps) out.push_back(set[0]);
      return out;
    }
    const double d0 = leftOf(a, b, set[0]), d1 = leftOf(a, b, set[1]);
    if (d0 < -eps && d1 < -eps) return out;
    Vec2 p0 = set[0], p1 = set[1];
    if (d0 < -eps) p0 = set[0] + (set[1] - set[0]) * (d0 / (d0 - d1));
    if (d1 < -eps) p1 = set[0] + (set[1] - set[0]) * (d0 / (d0 - d1));
    out.push_back(p0);
    out.push_back(p1);
    return out;
  }
  for (size_t i = 0; i < n; ++i) {
    const Vec2& cur = set[i];
    const Vec2& next = set[(i + 1) % n];
    const double dc = leftOf(a, b, cur), dn = leftOf(a, b, next);
    if (dc >= -eps) out.push_back(cur);
    if ((dc >= -eps) != (dn >= -eps)) out.push_back(cur + (next - cur) * (dc / (dc - dn)));
  }
  return out;
}

Vec2List segmentSegment(const Vec2List& p, const Vec2List& q, double eps) {
  const Vec2 d1 = p[1] - p[0], d2 = q[1] - q[0];
  const double denominator = cross(d1, d2);
  if (std::abs(denominator) <= eps * d1.norm() + eps * d2.norm()) {  // parallel
    if (std::abs(leftOf(p[0], p[1], q[0])) > eps) return {};
    const Vec2 u = d1.normalized();
    const double s0 = 0.0, s1 = d1.norm();
    const double t0 = u.dot(q[0] - p[0]), t1 = u.dot(q[1] - p[0]);
    const double lo = std::max(s0, std::min(t0, t1)), hi = std::min(s1, std::max(t0, t1));
    if (hi - lo <= eps) return {};  // end-to-end touch
    return {p[0] + lo * u, p[0] + hi * u};
  }
  const double t = cross(q[0] - p[0], d2) / denominator;
  const double s = cross(q[0] - p[0], d1) / denominator;
  const double slack_t = eps / d1.norm(), slack_s = eps / d2.norm();
  if (t < -slack_t || t > 1 + slack_t || s < -slack_s || s > 1 + slack_s) return {};
  return {p[0] + std::clamp(t, 0.0, 1.0) * d1};
}

}  // namespace

Vec2List convexHull(Vec2List points, double eps) {
  std::sort(points.begin(), points.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  Vec2List unique;
  for (const Vec2& p : points)
    if (std::none_of(unique.begin(), unique.end(), [&](const Vec2& u) { return (u - p).norm() <= eps; }))
      unique.push_back(p);
  if (unique.size() <= 2) return unique;

  // Andrew's monotone chain; a turn smaller than eps counts as straight.
  Vec2List hull(2 * unique.size());
  size_t k = 0;
  auto turnsLeft = [&](const Vec2& o, const Vec2& a, const Vec2& b) {
    return cross(a - o, b - o) > eps * (b - o).norm();
  };
  for (size_t i = 0; i < unique.size(); ++i) {
    while (k >= 2 && !turnsLeft(hull[k - 2], hull[k - 1], unique[i])) --k;
    hull[k++] = unique[i];
  }
  for (size_t i = unique.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && !turnsLeft(hull[k - 2], hull[k - 1], unique[i])) --k;
    hull[k++] = unique[i];
  }
  hull.resize(k - 1);
  if (hull.size() == 1) {  // all points on one line: keep its two ends
    hull = {unique.front(), unique.back()};
  }
  return hull;
}

Vec2List intersect(const Vec2List& p, const Vec2List& q, double eps) {
  if (p.empty() || q.empty()) return {};
  if (q.size() >= 3) {
    Vec2List result = p;
    for (size_t i = 0; i < q.size() && !result.empty(); ++i) result = clip(result, q[i], q[(i + 1) % q.size()], eps);
    return convexHull(result, eps);
  }
  if (p.size() >= 3) return intersect(q, p, eps);
  if (p.size() == 2 && q.size() == 2) return segmentSegment(p, q, eps);
  return {};  // a vertex against a vertex or an edge
}

}  // namespace unpile::contacts_detail
