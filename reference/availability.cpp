// SPDX-License-Identifier: MIT
#include "reference/availability.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <nlohmann/json.hpp>

#include "reference/oracle_geometry.hpp"
#include "sams/pipeline.hpp"

namespace sams::sim {
namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, false, true>;  // counter-clockwise, closed
using BMulti = bg::model::multi_polygon<BPolygon>;
using P = Vec2T<double>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxTurnPerPose = 0.5 * kPi / 180.0;  // rad
constexpr double kMaxMovePerPose = 0.005;               // m
constexpr int kMaxPoses = 20000;

double sinc(double x) { return std::fabs(x) < 1e-4 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

/// T(s, alpha) p of SPEC §1, in the stable form (no centre of rotation).
P motion(double s, double alpha, P p) {
  const double c = std::cos(alpha), sn = std::sin(alpha);
  const double t = s * sinc(alpha / 2);
  return {c * p.x - sn * p.y + t * std::cos(alpha / 2), sn * p.x + c * p.y + t * std::sin(alpha / 2)};
}

double cross3(P o, P a, P b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

std::vector<P> hull(std::vector<P> p) {
  std::sort(p.begin(), p.end(), [](P a, P b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  p.erase(std::unique(p.begin(), p.end(), [](P a, P b) { return a.x == b.x && a.y == b.y; }), p.end());
  if (p.size() < 3) return p;
  return oracle::monotone_chain(p, [](const P& a, const P& b, const P& c) {
    const double o = cross3(a, b, c);
    return o > 0 ? 1 : (o < 0 ? -1 : 0);
  });
}

double polygon_area(const std::vector<P>& h) {
  double a = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const P& p = h[i];
    const P& q = h[(i + 1) % h.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return a / 2;
}

BPolygon to_boost(const std::vector<P>& h) {
  BPolygon poly;
  for (const P& p : h) bg::append(poly.outer(), BPoint(p.x, p.y));
  bg::append(poly.outer(), BPoint(h.front().x, h.front().y));
  return poly;
}

/// Union of polygons[lo, hi) by halving (keeps the operands balanced).
BMulti union_range(const std::vector<BPolygon>& polygons, std::size_t lo, std::size_t hi) {
  if (hi - lo == 1) {
    BMulti m;
    m.push_back(polygons[lo]);
    return m;
  }
  const std::size_t mid = lo + (hi - lo) / 2;
  const BMulti a = union_range(polygons, lo, mid);
  const BMulti b = union_range(polygons, mid, hi);
  BMulti out;
  bg::union_(a, b, out);
  return out;
}

std::vector<P> footprint_hull(std::span<const Vec2> shape) {
  std::vector<P> pts;
  for (const Vec2& p : shape) pts.push_back({p.x, p.y});
  return hull(pts);
}

}  // namespace

namespace {

/// lower = area(union of the n + 1 poses), upper = area(union of the n sub-motion hulls).
std::pair<double, double> bracket(const std::vector<P>& f, double s, double alpha, int n) {
  const double ds = s / n, da = alpha / n;
  // V0_i: the tangent intersection of vertex i's first sub-arc (SPEC §2 step 2 construction).
  std::vector<P> v0;
  const double t = std::tan(da / 2);
  for (const P& p : f) {
    const P u2 = motion(ds, da, p);
    const P d{u2.x - p.x, u2.y - p.y};
    v0.push_back({p.x + 0.5 * (d.x + t * d.y), p.y + 0.5 * (d.y - t * d.x)});
  }
  std::vector<BPolygon> lower, upper;
  std::vector<P> prev;
  for (int k = 0; k <= n; ++k) {
    std::vector<P> pose;
    for (const P& p : f) pose.push_back(motion(ds * k, da * k, p));
    lower.push_back(to_boost(pose));
    if (k > 0) {
      std::vector<P> pts = prev;
      pts.insert(pts.end(), pose.begin(), pose.end());
      for (const P& q : v0) pts.push_back(motion(ds * (k - 1), da * (k - 1), q));
      upper.push_back(to_boost(hull(pts)));
    }
    prev = std::move(pose);
  }
  return {bg::area(union_range(lower, 0, lower.size())), bg::area(union_range(upper, 0, upper.size()))};
}

}  // namespace

SweptArea swept_area(std::span<const Vec2> shape, double s, double alpha, int poses) {
  SweptArea out;
  const std::vector<P> f = footprint_hull(shape);
  if (alpha == 0) {
    std::vector<P> both = f;
    for (const P& p : f) both.push_back({p.x + s, p.y});
    out.lower = out.upper = out.estimate = polygon_area(hull(both));
    out.poses = 2;
    return out;
  }
  if (poses > 1) {
    const auto [lo, hi] = bracket(f, s, alpha, poses - 1);
    out.lower = lo;
    out.upper = hi;
    out.estimate = 0.5 * (lo + hi);
    out.spread = hi - lo;
    out.poses = poses;
    return out;
  }
  // Vertex speed per unit lambda (constant along the motion): |(s - alpha y, alpha x)|.
  double path = 0;
  for (const P& p : f) path = std::max(path, std::hypot(s - alpha * p.y, alpha * p.x));
  int n = static_cast<int>(std::ceil(std::max({4.0, std::fabs(alpha) / kMaxTurnPerPose, path / kMaxMovePerPose})));
  n = std::min(n, kMaxPoses);
  // Both bounds converge as 1/n (the edges' envelopes leave a saw-tooth); Richardson from n and
  // 2 n poses, from each side, and their midpoint, kept inside the guaranteed bracket.
  const auto [lo1, hi1] = bracket(f, s, alpha, n);
  const auto [lo2, hi2] = bracket(f, s, alpha, 2 * n);
  const double from_below = 2 * lo2 - lo1, from_above = 2 * hi2 - hi1;
  out.lower = lo2;
  out.upper = hi2;
  out.estimate = std::clamp(0.5 * (from_below + from_above), lo2, hi2);
  out.spread = std::fabs(from_above - from_below);
  out.poses = 2 * n + 1;
  return out;
}

bool in_swept_set(std::span<const Vec2> shape, double s, double alpha, double x, double y) {
  const std::vector<P> f = footprint_hull(shape);
  auto inside = [&](P q) {
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (cross3(f[i], f[(i + 1) % f.size()], q) < 0) return false;
    }
    return true;
  };
  if (inside({x, y})) return true;
  if (alpha == 0) {
    // Preimage: the segment from (x, y) to (x - s, y); convex F is hit iff the segment crosses an edge.
    const P a{x, y}, b{x - s, y};
    for (std::size_t i = 0; i < f.size(); ++i) {
      const P c = f[i], d = f[(i + 1) % f.size()];
      const double d1 = cross3(c, d, a), d2 = cross3(c, d, b), d3 = cross3(a, b, c), d4 = cross3(a, b, d);
      if (((d1 <= 0 && d2 >= 0) || (d1 >= 0 && d2 <= 0)) && ((d3 <= 0 && d4 >= 0) || (d3 >= 0 && d4 <= 0))) return true;
    }
    return inside(b);
  }
  // Preimage: the arc about c = (0, s / alpha) from (x, y) turning by -alpha.
  const P c{0, s / alpha};
  const double r2 = (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y);
  const double phi0 = std::atan2(y - c.y, x - c.x);
  auto on_arc = [&](P q) {
    // Angle turned from (x, y) to q in the direction of -alpha, in [0, 2 pi).
    double d = std::atan2(q.y - c.y, q.x - c.x) - phi0;
    if (alpha > 0) d = -d;
    d = std::fmod(d, 2 * kPi);
    if (d < 0) d += 2 * kPi;
    return d <= std::fabs(alpha);
  };
  for (std::size_t i = 0; i < f.size(); ++i) {
    const P a = f[i], b = f[(i + 1) % f.size()];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double fx = a.x - c.x, fy = a.y - c.y;
    const double qa = dx * dx + dy * dy, qb = 2 * (fx * dx + fy * dy), qc = fx * fx + fy * fy - r2;
    const double disc = qb * qb - 4 * qa * qc;
    if (disc < 0) continue;
    for (const double sg : {-1.0, 1.0}) {
      const double tt = (-qb + sg * std::sqrt(disc)) / (2 * qa);
      if (tt >= 0 && tt <= 1 && on_arc({a.x + tt * dx, a.y + tt * dy})) return true;
    }
  }
  return false;
}

ZoneArea zone_area(std::span<const Vec2> shape, std::span<const BrakingMeasurement> table, const VelocityBox& box,
                   int arc_segments, const PhysicsConfig* physics) {
  ZoneArea out;
  VehicleConfig config;
  config.shape = shape;
  config.braking = table;
  config.latency = 0.0f;
  config.arc_segments = arc_segments;
  if (physics != nullptr) {
    config.has_physics = true;
    config.physics = *physics;
  }
  const auto vehicle = std::make_unique<Vehicle>();
  out.status = prepare_vehicle(config, vehicle.get(), &out.diagnostic);
  if (out.status != Status::safe) return out;
  const auto storage = std::make_unique<ZoneStorage>();
  const ZoneBuffers buffers = storage->buffers();
  Zone zone;
  out.status = compute_zone(*vehicle, box, buffers, &zone, &out.diagnostic);
  if (out.status != Status::safe) return out;
  out.box = zone.box;
  out.radius = zone.radius;
  std::vector<P> h;
  for (std::int32_t i = 0; i < zone.hull_count; ++i) h.push_back({buffers.hull[i].x, buffers.hull[i].y});
  double per = 0;
  for (std::size_t i = 0; i < h.size() && h.size() > 1; ++i) {
    const P& p = h[i];
    const P& q = h[(i + 1) % h.size()];
    per += std::hypot(q.x - p.x, q.y - p.y);
  }
  if (h.size() == 2) per = 2 * std::hypot(h[1].x - h[0].x, h[1].y - h[0].y);
  out.hull_area = h.size() >= 3 ? polygon_area(h) : 0.0;
  out.perimeter = per;
  const double q = zone.radius.q;
  out.area = out.hull_area + per * q + kPi * q * q;
  return out;
}

VelocityBox encoder_box(double v, double w, double error, double track) {
  const double vl = v - w * track / 2, vr = v + w * track / 2;
  double vmin = 1e300, vmax = -1e300, wmin = 1e300, wmax = -1e300;
  for (const double fl : {1 - error, 1 + error}) {
    for (const double fr : {1 - error, 1 + error}) {
      const double l = vl * fl, r = vr * fr;
      const double vv = (l + r) / 2, ww = (r - l) / track;
      vmin = std::min(vmin, vv);
      vmax = std::max(vmax, vv);
      wmin = std::min(wmin, ww);
      wmax = std::max(wmax, ww);
    }
  }
  // Rounded outward to float32: the box must contain the true (v, w).
  auto down = [](double x) {
    float f = static_cast<float>(x);
    return static_cast<double>(f) > x ? std::nextafter(f, -1e30f) : f;
  };
  auto up = [](double x) {
    float f = static_cast<float>(x);
    return static_cast<double>(f) < x ? std::nextafter(f, 1e30f) : f;
  };
  return VelocityBox{down(vmin), up(vmax), down(wmin), up(wmax)};
}

std::string availability_json(const SimVehicle& vehicle, AvailabilitySetup setup) {
  using json = nlohmann::json;
  if (setup.v_grid.empty()) {
    for (int i = 0; i <= 25; ++i) setup.v_grid.push_back(vehicle.v_max * i / 25.0);
  }
  if (setup.w_grid.empty()) {
    for (int j = 0; j <= 15; ++j) setup.w_grid.push_back(0.1 * j);
  }
  if (setup.fig18_speed <= 0) setup.fig18_speed = vehicle.v_max;
  const Footprint fp = footprint_of(vehicle.shape);
  const double d = fp.max_radius;

  json doc;
  doc["requirement"] = "AV-1";
  doc["vehicle"] = json::parse(vehicle_json(vehicle));
  doc["vehicle"]["name"] = setup.vehicle_name;
  doc["vehicle"]["D"] = d;
  doc["vehicle"]["footprint_area"] = fp.area;
  doc["vehicle"]["radius_of_gyration"] = std::sqrt(fp.mean_xx + fp.mean_yy);
  doc["setup"] = {{"latency", 0.0},
                  {"arc_segments", setup.arc_segments},
                  {"zone", "A(W; q) of the float32 core (sams::compute_zone) for the point box (v, v) x (w, w); "
                           "area = area(conv W) + perimeter q + pi q^2"},
                  {"true_area", "area swept by conv(shape) along the simulated stop T(lambda s, lambda alpha): "
                                "exact hull for translations, else Boost.Geometry unions of poses (a subset) and of "
                                "sub-motion hulls (a superset), Richardson-extrapolated from n and 2 n poses "
                                "(n: poses <= 0.5 deg and <= 5 mm apart)"},
                  {"factor", "zone area / true braking area"}};
  std::vector<std::vector<double>> tables_v;
  std::vector<MeasuredTable> tables;
  json jt = json::object();
  for (const int m : setup.measurement_counts) {
    const std::vector<double> speeds = equally_spaced_speeds(vehicle, m);
    tables.push_back(measure_table(vehicle, speeds));
    json rows = json::array();
    for (const auto& e : tables.back().core) rows.push_back({e.v, e.s});
    jt[std::to_string(m)] = rows;
  }
  doc["tables"] = jt;
  doc["grid"] = {{"v", setup.v_grid}, {"w", setup.w_grid}, {"layout", "rows over v, columns over w"}};

  const std::size_t nv = setup.v_grid.size(), nw = setup.w_grid.size();
  std::vector<std::vector<double>> true_area(nv, std::vector<double>(nw, 0.0));
  std::vector<std::vector<double>> stop_s(nv, std::vector<double>(nw, 0.0)), stop_a = stop_s;
  double worst_bracket = 0, worst_spread = 0;
  for (std::size_t i = 0; i < nv; ++i) {
    for (std::size_t j = 0; j < nw; ++j) {
      const float v = static_cast<float>(setup.v_grid[i]), w = static_cast<float>(setup.w_grid[j]);
      const StopResult r = simulate_stop(vehicle, v, w);
      stop_s[i][j] = r.s;
      stop_a[i][j] = r.alpha;
      const SweptArea a = swept_area(vehicle.shape, r.s, r.alpha);
      true_area[i][j] = a.estimate;
      worst_bracket = std::max(worst_bracket, a.relative_bracket());
      worst_spread = std::max(worst_spread, a.spread / a.estimate);
    }
  }
  doc["true_area"] = true_area;
  doc["true_area_accuracy"] = {{"guaranteed_relative_bracket_max", worst_bracket},
                                {"richardson_relative_spread_max", worst_spread}};
  doc["stop_s"] = stop_s;
  doc["stop_alpha"] = stop_a;

  json factors = json::object(), straight = json::object(), worst = json::object();
  for (std::size_t t = 0; t < tables.size(); ++t) {
    const std::string key = std::to_string(setup.measurement_counts[t]);
    std::vector<std::vector<double>> f(nv, std::vector<double>(nw, 0.0));
    json best = {{"factor", 0.0}};
    for (std::size_t i = 0; i < nv; ++i) {
      for (std::size_t j = 0; j < nw; ++j) {
        const float v = static_cast<float>(setup.v_grid[i]), w = static_cast<float>(setup.w_grid[j]);
        const ZoneArea z = zone_area(vehicle.shape, tables[t].core, VelocityBox{v, v, w, w}, setup.arc_segments);
        f[i][j] = z.status == Status::safe ? z.area / true_area[i][j] : std::nan("");
        if (z.status == Status::safe && f[i][j] > best["factor"].get<double>()) {
          best = {{"factor", f[i][j]}, {"v", setup.v_grid[i]}, {"w", setup.w_grid[j]}};
        }
      }
    }
    factors[key] = f;
    worst[key] = best;
    // Straight line: the w = 0 column (if the grid has it).
    for (std::size_t j = 0; j < nw; ++j) {
      if (setup.w_grid[j] != 0) continue;
      json col = json::array();
      json sbest = {{"factor", 0.0}};
      for (std::size_t i = 0; i < nv; ++i) {
        col.push_back(f[i][j]);
        if (setup.v_grid[i] > 0 && f[i][j] > sbest["factor"].get<double>()) {
          sbest = {{"factor", f[i][j]}, {"v", setup.v_grid[i]}};
        }
      }
      straight[key] = {{"v", setup.v_grid}, {"factor", col}, {"max", sbest}};
    }
  }
  doc["factor"] = factors;
  doc["straight"] = straight;
  doc["worst"] = worst;

  // Fig. 18: u = sqrt(v^2 + D^2 w^2) = fig18_speed, 2 measurements (the table whose count is 2).
  std::size_t two = 0;
  for (std::size_t t = 0; t < tables.size(); ++t) {
    if (setup.measurement_counts[t] == 2) two = t;
  }
  {
    json line = {{"u", setup.fig18_speed}, {"measurements", setup.measurement_counts[two]}};
    std::vector<double> ws, vs, dist, area;
    for (int k = 0; k <= 30; ++k) {
      const double w = 0.05 * k;
      const double v2 = setup.fig18_speed * setup.fig18_speed - d * d * w * w;
      if (v2 < 0) break;
      const float v = static_cast<float>(std::sqrt(v2)), wf = static_cast<float>(w);
      const StopResult r = simulate_stop(vehicle, v, wf);
      const CoreBm bm = core_braking_model(vehicle, tables[two].core, v, wf);
      const ZoneArea z = zone_area(vehicle.shape, tables[two].core, VelocityBox{v, v, wf, wf}, setup.arc_segments);
      if (bm.status != Status::safe || z.status != Status::safe) break;
      ws.push_back(w);
      vs.push_back(v);
      dist.push_back(bm.point.s / r.s);
      area.push_back(z.area / swept_area(vehicle.shape, r.s, r.alpha).estimate);
    }
    line["w"] = ws;
    line["v"] = vs;
    line["distance_factor"] = dist;
    line["area_factor"] = area;
    doc["fig18"] = line;
  }

  // Fig. 23 / 24: +-e on both wheel encoders, with the 2-measurement table.
  {
    std::vector<std::vector<double>> q(nv, std::vector<double>(nw, 0.0)), qn = q, growth = q;
    json qmax = {{"q", 0.0}};
    for (std::size_t i = 0; i < nv; ++i) {
      for (std::size_t j = 0; j < nw; ++j) {
        const double v = static_cast<float>(setup.v_grid[i]), w = static_cast<float>(setup.w_grid[j]);
        const VelocityBox box = encoder_box(v, w, setup.encoder_error, setup.track_width);
        const ZoneArea z = zone_area(vehicle.shape, tables[two].core, box, setup.arc_segments);
        const ZoneArea p = zone_area(vehicle.shape, tables[two].core,
                                     VelocityBox{static_cast<float>(v), static_cast<float>(v), static_cast<float>(w),
                                                 static_cast<float>(w)},
                                     setup.arc_segments);
        if (z.status != Status::safe || p.status != Status::safe) {
          q[i][j] = qn[i][j] = growth[i][j] = std::nan("");
          continue;
        }
        q[i][j] = z.radius.q;
        qn[i][j] = z.radius.q_a + z.radius.q_b;
        growth[i][j] = z.area / p.area;
        if (z.radius.q > qmax["q"].get<double>()) {
          qmax = {{"q", z.radius.q}, {"q_a_plus_q_b", qn[i][j]}, {"q_num", z.radius.q_num}, {"v", setup.v_grid[i]},
                  {"w", setup.w_grid[j]}};
        }
      }
    }
    double qn_max = 0;
    for (const auto& row : qn) {
      for (const double x : row) qn_max = std::isnan(x) ? qn_max : std::max(qn_max, x);
    }
    doc["encoder"] = {{"error", setup.encoder_error},
                      {"track_width", setup.track_width},
                      {"measurements", setup.measurement_counts[two]},
                      {"q", q},
                      {"q_a_plus_q_b", qn},
                      {"area_growth", growth},
                      {"max_q", qmax},
                      {"max_q_a_plus_q_b", qn_max}};
  }
  // What BM* costs (docs/braking-model.md): zone area over the true braking area under BM and
  // under BM* of the same table, straight, on the paper's aggressive curve (Fig. 18) and
  // spinning, for every table; and on straight driving with the encoder error, BM*'s zone over BM's.
  {
    const CorePhysics physics = core_physics(vehicle);
    const PhysicsConfig pc = physics.config();
    json star = json::object();
    const std::vector<std::pair<std::string, std::pair<float, float>>> motions = {
        {"straight", {2.0f, 0.0f}}, {"curved", {1.85f, 1.5f}}, {"spin", {0.0f, 1.5f}}};
    for (std::size_t t = 0; t < tables.size(); ++t) {
      json rows = json::object();
      for (const auto& [name, vw] : motions) {
        const auto [v, w] = vw;
        const StopResult r = simulate_stop(vehicle, v, w);
        const double truth = swept_area(vehicle.shape, r.s, r.alpha).estimate;
        const ZoneArea paper = zone_area(vehicle.shape, tables[t].core, VelocityBox{v, v, w, w}, setup.arc_segments);
        const ZoneArea bms = zone_area(vehicle.shape, tables[t].core, VelocityBox{v, v, w, w}, setup.arc_segments, &pc);
        rows[name] = {{"v", v}, {"w", w},
                      {"bm", paper.status == Status::safe ? json(paper.area / truth) : json(nullptr)},
                      {"bm_star", bms.status == Status::safe ? json(bms.area / truth) : json(nullptr)}};
      }
      star[std::to_string(setup.measurement_counts[t])] = rows;
    }
    double growth = 0;
    double growth_v = 0;
    for (const double v : setup.v_grid) {
      if (v <= 0) continue;
      const VelocityBox box = encoder_box(v, 0.0, setup.encoder_error, setup.track_width);
      const ZoneArea paper = zone_area(vehicle.shape, tables[two].core, box, setup.arc_segments);
      const ZoneArea bms = zone_area(vehicle.shape, tables[two].core, box, setup.arc_segments, &pc);
      if (paper.status != Status::safe || bms.status != Status::safe) continue;
      if (bms.area / paper.area > growth) {
        growth = bms.area / paper.area;
        growth_v = v;
      }
    }
    doc["bm_star"] = {{"motions", star},
                      {"straight_encoder_growth", {{"max", growth}, {"v", growth_v},
                                                   {"measurements", setup.measurement_counts[two]},
                                                   {"error", setup.encoder_error}}}};
  }
  doc["paper"] = {{"straight_overestimation", {{"1", 0.39}, {"2", 0.12}, {"9", 0.01}}},
                  {"worst_overestimation", {{"1", 0.62}, {"2", 0.34}, {"9", 0.27}}},
                  {"fig18_at_w_1_5", {{"distance", 0.11}, {"area", 0.13}}},
                  {"max_buffer_radius", 0.016}};
  auto nan_to_null = [](json& j, auto& self) -> void {
    if (j.is_number_float() && !std::isfinite(j.get<double>())) {
      j = nullptr;
    } else if (j.is_structured()) {
      for (auto& e : j) self(e, self);
    }
  };
  nan_to_null(doc, nan_to_null);
  return doc.dump(1);
}

}  // namespace sams::sim
