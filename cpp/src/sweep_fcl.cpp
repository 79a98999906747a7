/// @file sweep_fcl.cpp
/// @brief FCL backend of the sweep checks (docs/algorithm.md §5, "Sweep checks and global
/// path"): the 2D world lifted to the z = 0 plane, bodies as fcl::Sphere, polygons as extruded
/// fcl::Convex prisms, continuous collision by conservative advancement per segment on FCL's
/// distance query (FCL's own continuousCollide was late or missed axis-aligned crossings; its
/// CCDC_NAIVE solver samples coarsely; ray shooting and the polynomial solver miss shapes).
#include "sweep_fcl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include "sweep_geometry.hpp"
#include "uvswarm/check.hpp"

namespace uvswarm::detail {

namespace {

/// FCL cannot take a zero-radius sphere (degenerate support point): a point body is a sphere
/// of this radius [m] on the FCL path.
constexpr double kMinFclRadius_m = 1e-9;

fcl::Transform3d at(const Vec2& p) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = Vec3(p.x(), p.y(), 0.0);
  return tf;
}

/// Contact tolerance of the conservative advancement [m]: a gap at or below it is contact
/// (1 nm; FCL's GJK distance with distance_tolerance 1e-12 is accurate to well within it, and a
/// pass grazing at 1e-7 m stays a miss as in the analytic sweep).
constexpr double kCaTol_m = 1e-9;
/// Iteration cap of one segment's advancement (≈ sqrt(2R/gap) steps near a grazing pass);
/// reached only by passes grazing within a few nm, which are then reported as contact
/// (conservative: never late, never a miss).
constexpr int kCaMaxIter = 20000;

/// Contact fraction of two shapes moving by translation over one segment, or kNoContact.
///
/// Conservative advancement (Mirtich 1996) on FCL's distance query: for translating rigid
/// shapes the distance is 1-Lipschitz in the relative displacement, so it shrinks at most at
/// |Δa − Δb| per unit τ and advancing by d / |Δa − Δb| never passes the first contact.
/// FCL's own fcl::continuousCollide (CCDM_TRANS + CCDC_CONSERVATIVE_ADVANCEMENT) is not used:
/// it was late or reported no contact in 150 of 551 axis-aligned perpendicular crossings
/// (e.g. (100,100)->(110,100) against (105,95)->(105,105), radii 0.5: 0.4293 exact, none).
/// `inflate_m` is subtracted from FCL's distance: a moving disc of radius r against a prism is
/// a point (tiny sphere) inflated by r, since GJK between a sphere and a polytope corner stops
/// µm short of the true distance (a contact 1 µs late at 10 m/s) while point-vs-polytope GJK
/// terminates exactly.
double ca_fraction(const fcl::CollisionGeometryd& g1, const Vec2& a0, const Vec2& a1,
                   const fcl::CollisionGeometryd& g2, const Vec2& b0, const Vec2& b1,
                   double inflate_m = 0.0) {
  const Vec2 da = a1 - a0, db = b1 - b0;
  const double v_rel = (da - db).norm();
  fcl::DistanceRequestd req;
  req.gjk_solver_type = fcl::GST_INDEP;  // libccd's GJK degenerates on fcl::Convex (BUILD-NOTES)
  // GJK's termination tolerance (FCL sets it from distance_tolerance): the default 1e-6 left
  // errors of 1e-5 m at a prism corner, i.e. a contact 1 µs late at 10 m/s.
  req.distance_tolerance = 1e-12;
  double tau = 0.0;
  for (int it = 0; it < kCaMaxIter; ++it) {
    fcl::DistanceResultd res;
    fcl::distance(&g1, at(a0 + tau * da), &g2, at(b0 + tau * db), req, res);
    const double d = res.min_distance - inflate_m;  // <= 0 when touching or penetrating
    if (d <= kCaTol_m) return tau;
    if (!(v_rel > 0.0)) return kNoContact;  // no relative motion: the gap stays d
    tau += (d - 0.5 * kCaTol_m) / v_rel;
    if (tau > 1.0) return kNoContact;
  }
  return tau;
}

double signed_area2(const std::vector<Vec2>& v) {
  double a = 0.0;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
    a += v[j].x() * v[i].y() - v[i].x() * v[j].y();
  return a;
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

/// Prism over the polygon `ring` (counter-clockwise, indices into `v2`), z in [-h, h].
std::shared_ptr<fcl::ShapeBased> make_prism(const std::vector<Vec2>& v2,
                                            const std::vector<int>& ring, double h) {
  const int n = int(ring.size());
  auto verts = std::make_shared<std::vector<Vec3>>();
  verts->reserve(2 * n);
  for (int i : ring) verts->emplace_back(v2[i].x(), v2[i].y(), -h);
  for (int i : ring) verts->emplace_back(v2[i].x(), v2[i].y(), h);
  auto faces = std::make_shared<std::vector<int>>();
  faces->push_back(n);  // top, CCW seen from +z
  for (int i = 0; i < n; ++i) faces->push_back(n + i);
  faces->push_back(n);  // bottom, CCW seen from -z
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  for (int i = 0; i < n; ++i) {  // sides, CCW seen from outside
    const int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, j, n + j, n + i});
  }
  return std::make_shared<fcl::Convexd>(verts, n + 2, faces);
}

}  // namespace

bool polygon_is_convex(const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double c = cross(v[i], v[(i + 1) % n], v[(i + 2) % n]);
    const int s = (c > 0.0) - (c < 0.0);
    if (s == 0) continue;
    if (sign == 0) sign = s;
    if (s != sign) return false;
  }
  return sign != 0;
}

std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<Vec2>& v) {
  UVSWARM_CHECK(v.size() >= 3, "triangulate_polygon: " << v.size() << " vertices (allowed: >= 3)");
  std::vector<int> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0);
  if (signed_area2(v) < 0.0) std::reverse(idx.begin(), idx.end());
  std::vector<std::array<int, 3>> tris;
  while (idx.size() > 3) {
    const std::size_t m = idx.size();
    bool clipped = false;
    for (std::size_t i = 0; i < m && !clipped; ++i) {
      const int p = idx[(i + m - 1) % m], c = idx[i], q = idx[(i + 1) % m];
      const double turn = cross(v[p], v[c], v[q]);
      if (turn < 0.0) continue;  // reflex vertex
      bool ear = true;
      for (int k : idx) {
        if (k == p || k == c || k == q || turn == 0.0) continue;
        if (cross(v[p], v[c], v[k]) >= 0.0 && cross(v[c], v[q], v[k]) >= 0.0 &&
            cross(v[q], v[p], v[k]) >= 0.0) {
          ear = false;
          break;
        }
      }
      if (!ear) continue;
      if (turn > 0.0) tris.push_back({p, c, q});  // turn == 0: drop a collinear vertex
      idx.erase(idx.begin() + std::ptrdiff_t(i));
      clipped = true;
    }
    UVSWARM_CHECK(clipped, "triangulate_polygon: no ear found (polygon is not simple)");
  }
  if (cross(v[idx[0]], v[idx[1]], v[idx[2]]) > 0.0) tris.push_back({idx[0], idx[1], idx[2]});
  UVSWARM_CHECK(!tris.empty(), "triangulate_polygon: polygon has zero area");
  return tris;
}

FclObstacleShapes::FclObstacleShapes(const Obstacles& obstacles) {
  obstacles.validate();
  for (const CircleObstacle& c : obstacles.circles)
    shapes_.push_back({std::make_shared<fcl::Sphered>(std::max(c.radius_m, kMinFclRadius_m)),
                       Vec3(c.center_m.x(), c.center_m.y(), 0.0)});
  for (const PolygonObstacle& poly : obstacles.polygons) {
    const std::vector<Vec2>& v = poly.vertices_m;
    if (polygon_is_convex(v)) {
      std::vector<int> ring(v.size());
      std::iota(ring.begin(), ring.end(), 0);
      if (signed_area2(v) < 0.0) std::reverse(ring.begin(), ring.end());
      shapes_.push_back({make_prism(v, ring, kPrismHalfHeight_m), Vec3::Zero()});
      continue;
    }
    for (const auto& t : triangulate_polygon(v))
      shapes_.push_back({make_prism(v, {t[0], t[1], t[2]}, kPrismHalfHeight_m), Vec3::Zero()});
  }
  for (Placed& s : shapes_) s.shape->computeLocalAABB();
}

double FclObstacleShapes::distance(const Vec2& p_m, double r_m) const {
  const fcl::Sphered body(std::max(r_m, kMinFclRadius_m));
  const fcl::Transform3d tf = at(p_m);
  double best = std::numeric_limits<double>::infinity();
  for (const Placed& s : shapes_) {
    fcl::Transform3d tf_s = fcl::Transform3d::Identity();
    tf_s.translation() = s.translation_m;
    fcl::DistanceRequestd req;
    req.gjk_solver_type = fcl::GST_INDEP;  // same solver as the continuous checks
    fcl::DistanceResultd res;
    fcl::distance(&body, tf, s.shape.get(), tf_s, req, res);
    best = std::min(best, res.min_distance);
    if (best <= 0.0) break;
  }
  return best;
}

double FclObstacleShapes::first_contact_fraction(const Vec2& p0_m, const Vec2& p1_m,
                                                 double r_m) const {
  const fcl::Sphered point(kMinFclRadius_m);
  const double inflate_m = std::max(r_m - kMinFclRadius_m, 0.0);
  double best = kNoContact;
  for (const Placed& s : shapes_) {
    const Vec2 c(s.translation_m.x(), s.translation_m.y());
    const double tau = ca_fraction(point, p0_m, p1_m, *s.shape, c, c, inflate_m);
    if (tau >= 0.0 && (best < 0.0 || tau < best)) best = tau;
  }
  return best;
}

std::optional<double> fcl_first_contact_time(const SampledPath& a, double ra_m,
                                             const SampledPath& b, double rb_m,
                                             const std::vector<double>& rb_extra_m) {
  const std::size_t n = std::min(a.p_m.size(), b.p_m.size());
  auto extra = [&](std::size_t k) { return rb_extra_m.empty() ? 0.0 : rb_extra_m[k]; };
  const fcl::Sphered body_a(std::max(ra_m, kMinFclRadius_m));
  if (n == 1) {
    const double R = ra_m + rb_m + extra(0);
    if ((a.p_m[0] - b.p_m[0]).squaredNorm() <= R * R) return a.t0_s;
    return std::nullopt;
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    // Constant radius per segment: the larger end value (never later than the analytic root).
    const fcl::Sphered body_b(std::max(rb_m + std::max(extra(k), extra(k + 1)), kMinFclRadius_m));
    const double tau =
        ca_fraction(body_a, a.p_m[k], a.p_m[k + 1], body_b, b.p_m[k], b.p_m[k + 1]);
    if (tau >= 0.0) return a.t0_s + (double(k) + tau) * a.dt_s;
  }
  return std::nullopt;
}

std::optional<double> fcl_first_obstacle_contact_time(const SampledPath& a, double r_m,
                                                      const Obstacles& obstacles) {
  const FclObstacleShapes shapes(obstacles);
  if (shapes.size() == 0) return std::nullopt;
  if (a.p_m.size() == 1)
    return shapes.distance(a.p_m[0], r_m) <= 0.0 ? std::optional<double>(a.t0_s) : std::nullopt;
  for (std::size_t k = 0; k + 1 < a.p_m.size(); ++k) {
    const double tau = shapes.first_contact_fraction(a.p_m[k], a.p_m[k + 1], r_m);
    if (tau >= 0.0) return a.t0_s + (double(k) + tau) * a.dt_s;
  }
  return std::nullopt;
}

}  // namespace uvswarm::detail
