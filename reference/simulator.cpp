// SPDX-License-Identifier: MIT
#include "reference/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "reference/oracle_geometry.hpp"
#include "sams/braking_model.hpp"
#include "sams/vehicle.hpp"

namespace sams::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double cross(const Vec2T<double>& o, const Vec2T<double>& a, const Vec2T<double>& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// Andrew's monotone chain, counter-clockwise, collinear points dropped.
std::vector<Vec2T<double>> hull_of(std::vector<Vec2T<double>> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  p.erase(std::unique(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x == b.x && a.y == b.y; }),
          p.end());
  if (p.size() < 3) {
    return p;
  }
  return oracle::monotone_chain(p, [](const Vec2T<double>& a, const Vec2T<double>& b, const Vec2T<double>& c) {
    const double o = cross(a, b, c);
    return o > 0 ? 1 : (o < 0 ? -1 : 0);
  });
}

/// How the braking motion is integrated: coordinate q (the reference point's arc length s, or the
/// heading alpha), its initial speed z0 >= 0, the inertia I of q and each brake's lever, so that
/// brake i moves at z * lever_i and I dz/dt = -sum_i F_i(z lever_i) lever_i.
struct Motion {
  bool moving = false;
  bool straight = false;
  bool path = false;  ///< q = s (straight, or |v / w| >= 1 m: no overflow for huge radii); else q = alpha
  double cy = 0;      ///< v / w (unused when straight)
  double z0 = 0;
  double inertia = 0;
  double inertia_physical = 0;  ///< J_c, or m when straight
  std::vector<double> lever;
  double lever_bound = 1;  ///< displacement of any footprint point per unit of q
  double sign_v = 0;
  double sign_w = 0;
};

double sign_of(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

/// The mass distribution as the motion needs it: J about C0's origin per unit mass, and the mass
/// centre's y (the parallel-axis theorem gives J about any centre (0, R) from these).
struct Moments {
  double j0_per_mass = 0;
  double gy = 0;
};

Moments moments_of(const SimVehicle& vehicle, const Footprint& fp) {
  if (vehicle.explicit_moments) {
    return {vehicle.inertia / vehicle.mass, vehicle.cy};
  }
  return {fp.mean_xx + fp.mean_yy, fp.cy};
}

Motion motion_of(const SimVehicle& vehicle, const Footprint& fp, double v, double w) {
  const Moments mo = moments_of(vehicle, fp);
  Motion m;
  m.sign_v = sign_of(v);
  m.sign_w = sign_of(w);
  m.moving = v != 0 || w != 0;
  m.lever.assign(vehicle.brakes.size(), 1.0);
  if (w == 0) {
    m.straight = true;
    m.path = true;
    m.z0 = std::fabs(v);
    m.inertia = vehicle.mass;
    m.inertia_physical = vehicle.mass;
    m.lever_bound = 1;
    return m;
  }
  m.cy = v / w;
  if (std::fabs(m.cy) >= 1.0) {
    // Path form: q = s, speed z = |v|; a point p moves at |p - c| / |R| times the reference speed.
    const double r = m.cy;
    m.path = true;
    m.z0 = std::fabs(v);
    // J_c / R^2 = (J_0 / m - 2 y_g R + R^2) / R^2 about c = (0, R), written without R^2 (no overflow).
    const double mean = mo.j0_per_mass / (r * r) - 2.0 * mo.gy / r + 1.0;
    m.inertia = vehicle.mass * mean;
    m.inertia_physical = std::isfinite(r * r) ? vehicle.mass * mean * r * r : kInf;
    for (std::size_t i = 0; i < vehicle.brakes.size(); ++i) {
      m.lever[i] = std::hypot(vehicle.brakes[i].x / r, vehicle.brakes[i].y / r - 1.0);
    }
    double bound = 0;
    for (const auto& p : fp.hull) {
      bound = std::max(bound, std::hypot(p.x / r, p.y / r - 1.0));
    }
    m.lever_bound = bound;
    return m;
  }
  m.path = false;
  m.z0 = std::fabs(w);
  m.inertia = vehicle.mass * (mo.j0_per_mass - 2.0 * mo.gy * m.cy + m.cy * m.cy);
  m.inertia_physical = m.inertia;
  for (std::size_t i = 0; i < vehicle.brakes.size(); ++i) {
    m.lever[i] = std::hypot(vehicle.brakes[i].x, vehicle.brakes[i].y - m.cy);
  }
  double bound = 0;
  for (const auto& p : fp.hull) {
    bound = std::max(bound, std::hypot(p.x, p.y - m.cy));
  }
  m.lever_bound = bound;
  return m;
}

/// G(z) = sum_i F_i(z lever_i) lever_i (z >= 0; the force laws continue to z = 0 from above).
double resisting(const SimVehicle& vehicle, const Motion& m, double z) {
  double g = 0;
  for (std::size_t i = 0; i < vehicle.brakes.size(); ++i) {
    const double r = m.lever[i];
    if (r > 0) {
      g += brake_force(vehicle.brakes[i], z * r) * r;
    }
  }
  return g;
}

/// The vehicle comes to rest at a finite distance iff some non-viscous brake has a lever.
bool stops(const SimVehicle& vehicle, const Motion& m) {
  for (std::size_t i = 0; i < vehicle.brakes.size(); ++i) {
    if (vehicle.brakes[i].kind != BrakeKind::viscous && vehicle.brakes[i].c > 0 && m.lever[i] > 0) return true;
  }
  return false;
}

/// ... and in finite time iff some coulomb or power brake has a lever (G(0+) > 0).
bool stops_in_finite_time(const SimVehicle& vehicle, const Motion& m) {
  for (std::size_t i = 0; i < vehicle.brakes.size(); ++i) {
    const BrakeKind k = vehicle.brakes[i].kind;
    if ((k == BrakeKind::coulomb || k == BrakeKind::power) && vehicle.brakes[i].c > 0 && m.lever[i] > 0) return true;
  }
  return false;
}

/// Integrands in y (z = z0 y^2): dq/dy and dt/dy. Both are 0 at y = 0 for every vehicle that stops.
struct Integrand {
  const SimVehicle* vehicle;
  const Motion* m;
  bool time;
  double operator()(double y) const {
    if (y <= 0) return 0.0;
    const double z = m->z0 * y * y;
    const double g = resisting(*vehicle, *m, z);
    if (time) return 2.0 * m->inertia * m->z0 * y / g;
    return 2.0 * m->inertia * m->z0 * m->z0 * y * y * y / g;
  }
};

/// n RK4 steps of dq/dy = f(y) on [a, b] (Simpson's rule, since f does not depend on q).
double rk4_steps(const Integrand& f, double a, double b, std::int64_t n) {
  const double h = (b - a) / static_cast<double>(n);
  double sum = 0;
  double fa = f(a);
  for (std::int64_t k = 0; k < n; ++k) {
    const double y0 = a + h * static_cast<double>(k);
    const double y1 = k + 1 == n ? b : a + h * static_cast<double>(k + 1);
    const double f1 = f(y1);
    sum += (y1 - y0) / 6.0 * (fa + 4.0 * f(0.5 * (y0 + y1)) + f1);
    fa = f1;
  }
  return sum;
}

struct Integral {
  bool converged = true;
  double value = 0;
  double change = 0;  ///< |value - value at twice the step|, in q units
  std::int64_t steps = 0;
};

/// The breakpoints of the pieces in y: the force laws are smooth for w > 0, so one piece.
std::vector<double> pieces() { return {0.0, 1.0}; }

Integral integrate(const Integrand& f, const std::vector<double>& y, double tolerance_q,
                   const SimOptions& options) {
  Integral total;
  const double piece_tolerance = tolerance_q / static_cast<double>(y.size() - 1);
  for (std::size_t p = 0; p + 1 < y.size(); ++p) {
    const double a = y[p];
    const double b = y[p + 1];
    std::int64_t n = options.fixed_steps > 1 ? options.fixed_steps / 2 : 8;
    double coarse = rk4_steps(f, a, b, n);
    double fine = coarse;
    double change = 0;
    bool ok = false;
    while (true) {
      n *= 2;
      fine = rk4_steps(f, a, b, n);
      change = std::fabs(fine - coarse);
      if (options.fixed_steps > 0) {
        ok = true;
        break;
      }
      if (change <= piece_tolerance) {
        ok = true;
        break;
      }
      if (n >= options.max_steps) break;
      coarse = fine;
    }
    total.converged = total.converged && ok && std::isfinite(fine);
    total.value += fine;
    total.change += change;
    total.steps += n;
  }
  return total;
}

StopResult result_of(const Motion& m, double q) {
  StopResult r;
  r.straight = m.straight;
  r.centre_y = m.straight ? 0.0 : m.cy;
  r.inertia = m.inertia_physical;
  r.lever_bound = m.lever_bound;
  if (m.straight) {
    r.s = m.sign_v * q;
    r.alpha = 0;
  } else if (m.path) {
    r.s = m.sign_v * q;
    r.alpha = r.s / m.cy;
  } else {
    r.alpha = m.sign_w * q;
    r.s = r.alpha * m.cy;
  }
  return r;
}

bool vehicle_ok(const SimVehicle& vehicle, const Footprint& fp) {
  if (!(fp.area > 0) || !std::isfinite(fp.area)) return false;
  if (!(vehicle.mass > 0) || !std::isfinite(vehicle.mass)) return false;
  for (const Brake& b : vehicle.brakes) {
    if (!std::isfinite(b.x) || !std::isfinite(b.y) || !std::isfinite(b.c) || b.c < 0) return false;
  }
  return true;
}

float round_up_float(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

// The core's convexity test (vehicle_impl.hpp) for entry j, in double on the float values.
bool convex_at(const std::vector<BrakingMeasurement>& t, std::size_t j) {
  const double v1 = t[j].v, s1 = t[j].s;
  const double v0 = j > 0 ? double{t[j - 1].v} : 0.0, s0 = j > 0 ? double{t[j - 1].s} : 0.0;
  const double vp = j > 1 ? double{t[j - 2].v} : 0.0, sp = j > 1 ? double{t[j - 2].s} : 0.0;
  return !((s1 - s0) * (v0 - vp) < (s0 - sp) * (v1 - v0));
}

}  // namespace

const char* brake_kind_name(BrakeKind kind) {
  switch (kind) {
    case BrakeKind::coulomb: return "coulomb";
    case BrakeKind::proportional: return "proportional";
    case BrakeKind::power: return "power";
    case BrakeKind::viscous: return "viscous";
  }
  return "?";
}

const char* sim_status_name(SimStatus status) {
  switch (status) {
    case SimStatus::ok: return "ok";
    case SimStatus::never_stops: return "vehicle_never_stops";
    case SimStatus::not_converged: return "simulation_not_converged";
    case SimStatus::bad_vehicle: return "vehicle_invalid";
  }
  return "?";
}

double brake_force(const Brake& brake, double w) {
  switch (brake.kind) {
    case BrakeKind::coulomb: return brake.c;
    case BrakeKind::proportional: return brake.c * w;
    case BrakeKind::power: return w > 0 ? brake.c / w : 0.0;  // standing still, it does no work
    case BrakeKind::viscous: return brake.c * w * w;
  }
  return 0;
}

double Footprint::inertia_about(double mass, double px, double py) const {
  return mass * (mean_xx - 2.0 * px * cx + px * px + mean_yy - 2.0 * py * cy + py * py);
}

Footprint footprint_of(std::span<const Vec2> shape) {
  Footprint fp;
  std::vector<Vec2T<double>> pts;
  for (const Vec2& p : shape) {
    pts.push_back({p.x, p.y});
    fp.max_radius = std::max(fp.max_radius, std::hypot(double{p.x}, double{p.y}));
  }
  fp.hull = hull_of(pts);
  if (fp.hull.size() < 3) return fp;
  double a2 = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
  const std::size_t n = fp.hull.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = fp.hull[i];
    const auto& q = fp.hull[(i + 1) % n];
    const double c = p.x * q.y - q.x * p.y;
    a2 += c;
    sx += (p.x + q.x) * c;
    sy += (p.y + q.y) * c;
    sxx += (p.x * p.x + p.x * q.x + q.x * q.x) * c;
    syy += (p.y * p.y + p.y * q.y + q.y * q.y) * c;
  }
  fp.area = a2 / 2;
  fp.cx = sx / (3 * a2);
  fp.cy = sy / (3 * a2);
  fp.mean_xx = sxx / (6 * a2);
  fp.mean_yy = syy / (6 * a2);
  return fp;
}

StopResult simulate_stop(const SimVehicle& vehicle, double v, double w, const SimOptions& options) {
  const Footprint fp = footprint_of(vehicle.shape);
  StopResult bad;
  if (!vehicle_ok(vehicle, fp) || !std::isfinite(v) || !std::isfinite(w)) {
    bad.status = SimStatus::bad_vehicle;
    return bad;
  }
  const Motion m = motion_of(vehicle, fp, v, w);
  if (!m.moving) {
    StopResult r = result_of(m, 0.0);
    r.straight = true;
    return r;
  }
  if (!stops(vehicle, m)) {
    StopResult r = result_of(m, kInf);
    r.status = SimStatus::never_stops;
    return r;
  }
  const std::vector<double> y = pieces();
  const double tolerance_q = options.halving_tolerance / m.lever_bound;
  const Integral q = integrate(Integrand{&vehicle, &m, false}, y, tolerance_q, options);
  StopResult r = result_of(m, q.value);
  r.halving_change = q.change * m.lever_bound;
  r.steps = q.steps;
  r.status = q.converged ? SimStatus::ok : SimStatus::not_converged;
  if (stops_in_finite_time(vehicle, m)) {
    // Time is reported, not used by BM-3; 1e-9 relative is plenty.
    const Integral t = integrate(Integrand{&vehicle, &m, true}, y, 1e-9 * std::max(1e-3, q.value), options);
    r.time = t.value;
  } else {
    r.time = kInf;
  }
  return r;
}

StopResult simulate_stop_in_time(const SimVehicle& vehicle, double v, double w, std::int64_t steps) {
  const Footprint fp = footprint_of(vehicle.shape);
  StopResult bad;
  if (!vehicle_ok(vehicle, fp) || !std::isfinite(v) || !std::isfinite(w) || steps < 1) {
    bad.status = SimStatus::bad_vehicle;
    return bad;
  }
  const Motion m = motion_of(vehicle, fp, v, w);
  if (!m.moving) return result_of(m, 0.0);
  if (!stops_in_finite_time(vehicle, m)) {
    StopResult r = result_of(m, kInf);
    r.status = SimStatus::never_stops;
    return r;
  }
  // Time to standstill from the speed-domain integral, only to size the steps.
  const StopResult ref = simulate_stop(vehicle, v, w);
  const double dt = ref.time / static_cast<double>(steps);
  // F = c / w diverges at standstill, where RK4's stages would meet it: here (only) power brakes
  // are capped at c / kPowerCreepSpeed, which moves a stop by at most m w_c^3 / (6 c).
  auto accel = [&](double z) {
    const double zz = std::max(z, 0.0);
    double g = 0;
    for (std::size_t i = 0; i < vehicle.brakes.size(); ++i) {
      const double r = m.lever[i];
      if (r > 0) {
        const Brake& b = vehicle.brakes[i];
        g += (b.kind == BrakeKind::power ? b.c / std::max(zz * r, kPowerCreepSpeed) : brake_force(b, zz * r)) * r;
      }
    }
    return -g / m.inertia;
  };
  struct State {
    double z, q;
  };
  auto rk4 = [&](State s, double h) {
    const double k1z = accel(s.z), k1q = s.z;
    const double k2z = accel(s.z + 0.5 * h * k1z), k2q = s.z + 0.5 * h * k1z;
    const double k3z = accel(s.z + 0.5 * h * k2z), k3q = s.z + 0.5 * h * k2z;
    const double k4z = accel(s.z + h * k3z), k4q = s.z + h * k3z;
    return State{s.z + h / 6 * (k1z + 2 * k2z + 2 * k3z + k4z), s.q + h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q)};
  };
  State s{m.z0, 0.0};
  std::int64_t taken = 0;
  for (std::int64_t guard = 0; guard < 4 * steps + 16; ++guard) {
    const State next = rk4(s, dt);
    ++taken;
    if (next.z > 0) {
      s = next;
      continue;
    }
    // Event: the speed reaches 0 within this step. Bisection on the step length.
    double lo = 0, hi = dt;
    for (int it = 0; it < 200 && hi - lo > 0; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      (rk4(s, mid).z > 0 ? lo : hi) = mid;
    }
    s = rk4(s, hi);
    break;
  }
  StopResult r = result_of(m, s.q);
  r.steps = taken;
  r.time = ref.time;
  return r;
}

std::vector<double> default_table_speeds(const SimVehicle& vehicle) {
  return {static_cast<float>(vehicle.v_max / 2), static_cast<float>(vehicle.v_max)};
}

std::vector<double> equally_spaced_speeds(const SimVehicle& vehicle, int m) {
  std::vector<double> v;
  for (int j = 1; j <= m; ++j) {
    v.push_back(static_cast<float>(vehicle.v_max * j / m));
  }
  return v;
}

MeasuredTable measure_table(const SimVehicle& vehicle, std::span<const double> speeds, const SimOptions& options) {
  MeasuredTable t;
  for (const double speed : speeds) {
    const double v = static_cast<float>(speed);
    const StopResult r = simulate_stop(vehicle, v, 0.0, options);
    if (r.status != SimStatus::ok) {
      t.status = r.status;
      return t;
    }
    t.v.push_back(v);
    t.s.push_back(r.s);
    t.core.push_back({static_cast<float>(v), round_up_float(r.s)});
  }
  // Rounding repair: raise s_j (never lower anything) one ulp at a time until the core's exact
  // convexity test passes, at most kMaxRaiseUlps per entry. A table that needs more is not a
  // rounding artefact: it is left as measured, and the core rejects it.
  constexpr int kMaxRaiseUlps = 32;
  std::vector<BrakingMeasurement> repaired = t.core;
  bool ok = true;
  for (std::size_t j = 1; j < repaired.size() && ok; ++j) {
    for (int k = 0; !convex_at(repaired, j); ++k) {
      if (k == kMaxRaiseUlps) {
        ok = false;
        break;
      }
      repaired[j].s = std::nextafter(repaired[j].s, std::numeric_limits<float>::infinity());
    }
  }
  if (ok) t.core = repaired;
  return t;
}

SimVehicle float_vehicle(const SimVehicle& vehicle) {
  SimVehicle f = vehicle;
  f.mass = static_cast<float>(vehicle.mass);
  f.brakes.clear();
  for (const Brake& b : vehicle.brakes) {
    f.brakes.push_back({static_cast<float>(b.x), static_cast<float>(b.y), b.kind, static_cast<float>(b.c)});
  }
  if (!vehicle.explicit_moments) {
    const Footprint fp = footprint_of(vehicle.shape);
    f.explicit_moments = true;
    f.inertia = fp.inertia_about(vehicle.mass, 0.0, 0.0);
    f.cx = fp.cx;
    f.cy = fp.cy;
  }
  f.inertia = round_up_float(f.inertia);
  f.cx = static_cast<float>(f.cx);
  f.cy = static_cast<float>(f.cy);
  return f;
}

CorePhysics core_physics(const SimVehicle& vehicle) {
  CorePhysics p;
  const SimVehicle f = float_vehicle(vehicle);
  for (const Brake& b : f.brakes) {
    p.brakes.push_back(sams::Brake{{static_cast<float>(b.x), static_cast<float>(b.y)}, b.kind, static_cast<float>(b.c)});
  }
  p.mass = static_cast<float>(f.mass);
  p.inertia = static_cast<float>(f.inertia);
  p.centroid = {static_cast<float>(f.cx), static_cast<float>(f.cy)};
  return p;
}

PhysicsConfig CorePhysics::config() const {
  PhysicsConfig c;
  c.mass = mass;
  c.brakes = brakes;
  c.inertia = inertia;
  c.centroid = centroid;
  return c;
}

CoreBm core_braking_model(const SimVehicle& vehicle, std::span<const BrakingMeasurement> table, float v, float w,
                          Model model) {
  CoreBm out;
  VehicleConfig config;
  config.shape = vehicle.shape;
  config.braking = table;
  config.latency = 0.0f;
  config.arc_segments = kDefaultArcSegments;
  const CorePhysics physics = core_physics(vehicle);
  if (model == Model::star) {
    config.has_physics = true;
    config.physics = physics.config();
  }
  const auto prepared = std::make_unique<Vehicle>();
  out.status = prepare_vehicle(config, prepared.get(), &out.diagnostic);
  if (out.status != Status::safe) return out;
  out.status = braking_model(*prepared, v, w, &out.point, &out.diagnostic);
  if (out.status != Status::safe) return out;
  out.status = braking_model_interval(*prepared, VelocityBox{v, v, w, w}, &out.box, &out.diagnostic);
  return out;
}

namespace {

/// |sim| / |bound| where bound is the enclosure's end on the side of `sign` (0 / 0 = 0).
double ratio_of(double sim, double lo, double hi, double sign) {
  if (sign == 0) return sim == 0 ? 0.0 : kInf;
  const double bound = sign > 0 ? hi : lo;
  if (bound == 0) return sim == 0 ? 0.0 : kInf;
  return sim / bound;
}

bool same_sign_or_zero(double x, double sign) { return x == 0 || sign_of(x) == sign; }

}  // namespace

Bm3Check check_bm3(const SimVehicle& vehicle, std::span<const BrakingMeasurement> table, float v, float w,
                   const SimOptions& options, Model model) {
  Bm3Check c;
  c.bm = core_braking_model(vehicle, table, v, w, model);
  c.core_status = c.bm.status;
  c.stop = simulate_stop(model == Model::star ? float_vehicle(vehicle) : vehicle, v, w, options);
  c.sim_status = c.stop.status;
  if (c.core_status != Status::safe || c.sim_status != SimStatus::ok) {
    c.holds = false;
    return c;
  }
  const double sv = sign_of(v), sw = sign_of(w);
  c.s_ratio = ratio_of(c.stop.s, c.bm.box.s_min, c.bm.box.s_max, sv);
  c.alpha_ratio = ratio_of(c.stop.alpha, c.bm.box.alpha_min, c.bm.box.alpha_max, sw);
  c.signs_agree = same_sign_or_zero(c.stop.s, sv) && same_sign_or_zero(c.stop.alpha, sw);
  c.holds = c.signs_agree && c.s_ratio <= 1.0 && c.alpha_ratio <= 1.0;
  return c;
}

// ---------------------------------------------------------------------------------------------
// Vehicle file.

namespace {

using json = nlohmann::json;

std::string number_text(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

FileError error(const char* status, const std::string& origin, const std::string& text) {
  return FileError{status, std::string(status) + ": " + origin + ": " + text + "."};
}

std::string what_is(const json& j) {
  switch (j.type()) {
    case json::value_t::array: return "an array of " + std::to_string(j.size()) + " elements";
    case json::value_t::object: return "an object";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return j.get<bool>() ? "true" : "false";
    case json::value_t::null: return "null";
    default: return "the number " + j.dump();
  }
}

class Reader {
 public:
  explicit Reader(const std::string& origin) : origin_(origin) {}
  std::optional<FileError> failure;

  bool object(const json& j, const std::string& path, std::initializer_list<const char*> known,
              std::initializer_list<const char*> required) {
    if (failure) return false;
    if (!j.is_object()) {
      failure = error("config_field_wrong_type", origin_, path + " must be an object, not " + what_is(j));
      return false;
    }
    for (const auto& [key, value] : j.items()) {
      (void)value;
      if (std::find_if(known.begin(), known.end(), [&](const char* k) { return key == k; }) == known.end()) {
        failure = error("config_field_unknown", origin_,
                        "unknown field \"" + key + "\" in " + path + " (a typo must not drop a setting)");
        return false;
      }
    }
    for (const char* r : required) {
      if (!j.contains(r)) {
        failure = error("config_field_missing", origin_, "required field \"" + std::string(r) + "\" is missing in " + path);
        return false;
      }
    }
    return true;
  }

  bool number(const json& j, const std::string& path, double* out) {
    if (failure) return false;
    if (!j.is_number()) {
      failure = error("config_field_wrong_type", origin_, path + " must be a number, not " + what_is(j));
      return false;
    }
    const double v = j.get<double>();
    if (!std::isfinite(v)) {
      failure = error("config_value_not_float32", origin_, path + " = " + j.dump() + " is not finite");
      return false;
    }
    *out = v;
    return true;
  }

  bool float32(const json& j, const std::string& path, float* out) {
    double d = 0;
    if (!number(j, path, &d)) return false;
    if (std::fabs(d) > std::numeric_limits<float>::max()) {
      failure = error("config_value_not_float32", origin_, path + " = " + number_text(d) +
                                                              " is beyond the float32 range of +/-3.40282347e+38");
      return false;
    }
    *out = static_cast<float>(d);
    return true;
  }

  bool pair(const json& j, const std::string& path, double* x, double* y) {
    if (failure) return false;
    if (!j.is_array()) {
      failure = error("config_field_wrong_type", origin_, path + " must be an array [x, y], not " + what_is(j));
      return false;
    }
    if (j.size() != 2) {
      failure = error("config_field_wrong_length", origin_,
                      path + " must have 2 elements [x, y], not " + std::to_string(j.size()));
      return false;
    }
    return number(j[0], path + "[0]", x) && number(j[1], path + "[1]", y);
  }

  void out_of_range(const std::string& path, double value, const std::string& rule) {
    failure = error("vehicle_value_out_of_range", origin_, path + " = " + number_text(value) + " " + rule);
  }

 private:
  const std::string& origin_;
};

}  // namespace

std::optional<FileError> parse_vehicle_json(std::string_view text, const std::string& origin, SimVehicle* out) {
  // Duplicate keys: nlohmann keeps the last one silently; the callback sees every key.
  std::vector<std::set<std::string>> open;
  std::optional<std::string> duplicate;
  const json::parser_callback_t cb = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) {
      open.emplace_back();
    } else if (event == json::parse_event_t::object_end) {
      if (!open.empty()) open.pop_back();
    } else if (event == json::parse_event_t::key && !open.empty()) {
      const std::string k = parsed.get<std::string>();
      if (!open.back().insert(k).second && !duplicate) duplicate = k;
    }
    return true;
  };
  json root;
  try {
    root = json::parse(text.begin(), text.end(), cb, true, false);
  } catch (const json::exception& e) {  // parse_error, or out_of_range 406 (a number beyond double)
    std::string what = e.what();
    if (const auto end = what.find("] "); end != std::string::npos) what.erase(0, end + 2);
    return error("config_json_syntax", origin, what);
  }
  if (duplicate) {
    return error("config_field_duplicate", origin,
                 "field \"" + *duplicate + "\" appears twice (the second would silently replace the first)");
  }
  Reader r(origin);
  SimVehicle v;
  if (!r.object(root, "the vehicle", {"shape", "mass", "v_max", "brakes"}, {"shape", "mass", "v_max", "brakes"})) {
    return r.failure;
  }
  const json& shape = root["shape"];
  if (!shape.is_array()) return error("config_field_wrong_type", origin, "shape must be an array of [x, y], not " + what_is(shape));
  if (shape.empty() || shape.size() > static_cast<std::size_t>(kMaxShapePoints)) {
    return error("vehicle_value_out_of_range", origin,
                 "shape has " + std::to_string(shape.size()) + " points; it needs 3 to " +
                     std::to_string(kMaxShapePoints) + " points with a positive area");
  }
  for (std::size_t i = 0; i < shape.size(); ++i) {
    const std::string path = "shape[" + std::to_string(i) + "]";
    double x = 0, y = 0;
    if (!r.pair(shape[i], path, &x, &y)) return r.failure;
    for (int k = 0; k < 2; ++k) {
      const double c = k == 0 ? x : y;
      if (std::fabs(c) > kMaxCoordinate) {
        r.out_of_range(path + "[" + std::to_string(k) + "]", c, "is beyond the +/-100 m of SPEC §3");
        return r.failure;
      }
    }
    v.shape.push_back({static_cast<float>(x), static_cast<float>(y)});
  }
  if (!(footprint_of(v.shape).area > 0)) {
    return error("footprint_degenerate", origin,
                 "conv(shape) has no area (fewer than three points off one line), so it has no mass distribution");
  }
  if (!r.number(root["mass"], "mass", &v.mass)) return r.failure;
  if (!(v.mass > 0)) {
    r.out_of_range("mass", v.mass, "must be positive (kg)");
    return r.failure;
  }
  if (!r.number(root["v_max"], "v_max", &v.v_max)) return r.failure;
  if (!(v.v_max > 0) || v.v_max > kMaxTableSpeed) {
    r.out_of_range("v_max", v.v_max, "must be in (0, 30] m/s (the table speed range of SPEC §3)");
    return r.failure;
  }
  const json& brakes = root["brakes"];
  if (!brakes.is_array()) return error("config_field_wrong_type", origin, "brakes must be an array of objects, not " + what_is(brakes));
  if (brakes.empty()) {
    return error("vehicle_value_out_of_range", origin, "brakes is empty; a vehicle needs at least one brake");
  }
  for (std::size_t i = 0; i < brakes.size(); ++i) {
    const std::string path = "brakes[" + std::to_string(i) + "]";
    if (!r.object(brakes[i], path, {"at", "kind", "c"}, {"at", "kind", "c"})) return r.failure;
    Brake b;
    if (!r.pair(brakes[i]["at"], path + ".at", &b.x, &b.y)) return r.failure;
    const json& kind = brakes[i]["kind"];
    if (!kind.is_string()) {
      return error("config_field_wrong_type", origin, path + ".kind must be a string, not " + what_is(kind));
    }
    const std::string k = kind.get<std::string>();
    if (k == "coulomb") b.kind = BrakeKind::coulomb;
    else if (k == "proportional") b.kind = BrakeKind::proportional;
    else if (k == "power") b.kind = BrakeKind::power;
    else if (k == "viscous") b.kind = BrakeKind::viscous;
    else {
      return error("brake_kind_unknown", origin,
                   path + ".kind = " + json(k).dump() + " is not one of coulomb, proportional, power, viscous");
    }
    if (!r.number(brakes[i]["c"], path + ".c", &b.c)) return r.failure;
    if (!(b.c > 0)) {
      r.out_of_range(path + ".c", b.c, "must be positive");
      return r.failure;
    }
    v.brakes.push_back(b);
  }
  *out = std::move(v);
  return std::nullopt;
}

std::optional<FileError> load_vehicle_file(const std::string& path, SimVehicle* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return error("config_file_unreadable", path, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return error("config_file_unreadable", path, "cannot read the file");
  const std::string s = text.str();
  if (s.size() > (std::size_t{16} << 20)) return error("config_file_too_large", path, "the file is larger than 16 MiB");
  return parse_vehicle_json(s, path, out);
}

std::string vehicle_json(const SimVehicle& vehicle) {
  auto num = [](double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return std::string(b);
  };
  std::string out = "{\"shape\": [";
  for (std::size_t i = 0; i < vehicle.shape.size(); ++i) {
    out += (i ? ", [" : "[") + number_text(vehicle.shape[i].x) + ", " + number_text(vehicle.shape[i].y) + "]";
  }
  out += "], \"mass\": " + num(vehicle.mass) + ", \"v_max\": " + num(vehicle.v_max) + ", \"brakes\": [";
  for (std::size_t i = 0; i < vehicle.brakes.size(); ++i) {
    const Brake& b = vehicle.brakes[i];
    out += std::string(i ? ", " : "") + "{\"at\": [" + num(b.x) + ", " + num(b.y) + "], \"kind\": \"" +
           brake_kind_name(b.kind) + "\", \"c\": " + num(b.c) + "}";
  }
  out += "]}";
  return out;
}

}  // namespace sams::sim
