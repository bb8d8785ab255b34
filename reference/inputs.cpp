// SPDX-License-Identifier: MIT
#include "reference/inputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "scenes/demo_vehicle.hpp"

namespace sams::reference {

namespace {

std::string num(float x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", static_cast<double>(x));
  return buffer;
}

std::string pair(float a, float b) { return "[" + num(a) + ", " + num(b) + "]"; }

}  // namespace

std::string Input::to_json() const {
  std::string s = "{\"name\": \"" + name + "\", \"config\": {\"shape\": [";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    s += (i ? ", " : "") + pair(shape[i].x, shape[i].y);
  }
  s += "], \"braking\": [";
  for (std::size_t j = 0; j < braking.size(); ++j) {
    s += (j ? ", " : "") + pair(braking[j].v, braking[j].s);
  }
  s += "], \"latency\": " + num(latency) + ", \"arc_segments\": " + std::to_string(arc_segments);
  if (has_scanner) {
    s += ", \"scanner\": {\"pose\": [" + num(scanner.x) + ", " + num(scanner.y) + ", " + num(scanner.theta) +
         "], \"fov\": " + pair(scanner.fov_min, scanner.fov_max) +
         ", \"sectors\": " + std::to_string(scanner.sectors) + ", \"unit\": " + num(scanner.unit) + "}";
  }
  s += physics_members_json(*this);
  s += "}, \"v\": " + pair(velocity.v_min, velocity.v_max) + ", \"w\": " + pair(velocity.w_min, velocity.w_max) +
       "}";
  return s;
}

Input Input::from_json(const std::string& text) {
  using nlohmann::json;
  try {
    const json j = json::parse(text);
    const json& c = j.at("config");
    Input in;
    in.name = j.value("name", std::string("from_json"));
    for (const auto& p : c.at("shape")) {
      in.shape.push_back({p.at(0).get<float>(), p.at(1).get<float>()});
    }
    for (const auto& b : c.at("braking")) {
      in.braking.push_back({b.at(0).get<float>(), b.at(1).get<float>()});
    }
    in.latency = c.at("latency").get<float>();
    in.arc_segments = c.value("arc_segments", kDefaultArcSegments);
    if (c.contains("scanner")) {
      const json& sc = c.at("scanner");
      in.has_scanner = true;
      in.scanner = ScannerConfig{sc.at("pose").at(0).get<float>(), sc.at("pose").at(1).get<float>(),
                                 sc.at("pose").at(2).get<float>(), sc.at("fov").at(0).get<float>(),
                                 sc.at("fov").at(1).get<float>(), sc.at("sectors").get<std::int32_t>(),
                                 sc.at("unit").get<float>()};
    }
    if (c.contains("physics")) {  // explicit moments: to_json writes what the core got
      const json& ph = c.at("physics");
      in.has_physics = true;
      in.mass = ph.at("mass").get<float>();
      for (const auto& b : ph.at("brakes")) {
        const json& kind = b.at("kind");
        std::size_t k = 0;
        while (kind.is_string() && k < kBrakeKindNames.size() && kBrakeKindNames[k] != kind.get<std::string>()) {
          ++k;
        }
        if (kind.is_string() && k == kBrakeKindNames.size()) {
          throw std::runtime_error("Input::from_json: unknown brake kind " + kind.dump());
        }
        in.brakes.push_back(Brake{{b.at("at").at(0).get<float>(), b.at("at").at(1).get<float>()},
                                  static_cast<BrakeKind>(kind.is_string() ? k : kind.get<std::size_t>()),
                                  b.at("c").get<float>()});
      }
      in.inertia = ph.at("inertia").get<float>();
      in.centroid = Vec2{ph.at("centroid").at(0).get<float>(), ph.at("centroid").at(1).get<float>()};
    }
    in.paper_braking_model = c.value("braking_model", std::string()) == "paper";
    in.velocity = VelocityBox{j.at("v").at(0).get<float>(), j.at("v").at(1).get<float>(),
                              j.at("w").at(0).get<float>(), j.at("w").at(1).get<float>()};
    return in;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("Input::from_json: ") + e.what());
  }
}

std::vector<Input> demo_inputs() {
  Input base;
  static_cast<OwnedConfig&>(base) = scenes::DemoVehicle();
  const struct {
    const char* name;
    VelocityBox box;
  } boxes[] = {
      {"demo/straight", {1.96f, 2.04f, -0.16f, 0.16f}},  // 2 m/s, +-2 % per wheel, track 0.5 m
      {"demo/straight_exact", {1.96f, 2.04f, 0.0f, 0.0f}},
      {"demo/curve", scenes::demo_velocity_box()},
      {"demo/spin", {-0.02f, 0.02f, 0.9f, 1.1f}},
      {"demo/reverse", {-1.02f, -0.98f, -0.08f, 0.08f}},
      {"demo/standstill", {0.0f, 0.0f, 0.0f, 0.0f}},
      {"demo/wide", {0.0f, 2.5f, -1.0f, 1.0f}},
      {"demo/fast", {3.6f, 3.7f, -0.1f, 0.1f}},
  };
  std::vector<Input> out;
  for (const auto& b : boxes) {
    Input in = base;
    in.name = b.name;
    in.velocity = b.box;
    out.push_back(in);
  }
  return out;
}

namespace {

class Random {
 public:
  explicit Random(std::uint64_t seed) : rng_(seed * 0x9E3779B97F4A7C15ULL + 12345U) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  std::mt19937_64& engine() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

Vec2 to_float(double x, double y) { return {static_cast<float>(x), static_cast<float>(y)}; }

std::vector<Vec2> random_shape(Random& r, std::string* kind) {
  std::vector<Vec2> shape;
  const double pick = r.uniform(0, 1);
  const double scale = r.chance(0.05) ? r.uniform(5, 30) : 1.0;
  if (pick < 0.35) {
    *kind = "rectangle";
    const double x0 = -r.uniform(0.1, 1.5) * scale;
    const double x1 = r.uniform(0.1, 1.5) * scale;
    const double hw = r.uniform(0.15, 1.0) * scale;
    shape = {to_float(x1, hw), to_float(x0, hw), to_float(x0, -hw), to_float(x1, -hw)};
  } else if (pick < 0.65) {
    *kind = "convex";
    const int n = r.integer(3, 16);
    const double a = r.uniform(0.2, 2.0) * scale;
    const double b = r.uniform(0.2, 2.0) * scale;
    const double cx = r.uniform(-0.3, 0.3) * a;
    const double cy = r.uniform(-0.3, 0.3) * b;
    std::vector<double> angles;
    for (int i = 0; i < n; ++i) {
      angles.push_back(r.uniform(0, 2 * std::numbers::pi));
    }
    std::sort(angles.begin(), angles.end());
    for (const double t : angles) {
      shape.push_back(to_float(cx + a * std::cos(t), cy + b * std::sin(t)));
    }
  } else if (pick < 0.90) {
    *kind = "nonconvex";
    const int n = r.integer(4, 24);
    const double radius = r.uniform(0.3, 2.0) * scale;
    const double cx = r.uniform(-0.3, 0.3) * radius;
    const double cy = r.uniform(-0.3, 0.3) * radius;
    for (int i = 0; i < n; ++i) {
      const double t = 2 * std::numbers::pi * (i + r.uniform(0, 0.8)) / n;
      const double rr = radius * r.uniform(0.4, 1.0);
      shape.push_back(to_float(cx + rr * std::cos(t), cy + rr * std::sin(t)));
    }
  } else if (pick < 0.95) {
    *kind = "cloud";
    const int n = r.integer(40, 64);
    const double radius = r.uniform(0.3, 2.0) * scale;
    for (int i = 0; i < n; ++i) {
      if (i > 0 && r.chance(0.1)) {
        shape.push_back(shape[static_cast<std::size_t>(r.integer(0, i - 1))]);  // duplicate
        continue;
      }
      const double t = r.uniform(0, 2 * std::numbers::pi);
      const double rr = radius * std::sqrt(r.uniform(0, 1));
      shape.push_back(to_float(rr * std::cos(t), rr * std::sin(t)));
    }
  } else {
    const int n = r.integer(1, 3);
    *kind = n == 1 ? "point" : (n == 2 ? "segment" : "collinear");
    const double x = r.uniform(-0.5, 0.5);
    const double y = r.uniform(-0.5, 0.5);
    const double dx = r.uniform(0.2, 1.0);
    for (int i = 0; i < n; ++i) {
      // Powers of two keep collinear points exactly collinear in float.
      shape.push_back(to_float(x + dx * i * 0.5, y));
    }
  }
  if (shape.size() > 2 && r.chance(0.3)) {
    *kind += "_shuffled";
    std::shuffle(shape.begin(), shape.end(), r.engine());
  }
  return shape;
}

Vec2 random_scanner_position(Random& r, const std::vector<Vec2>& shape, std::string* kind) {
  const auto n = static_cast<int>(shape.size());
  const double pick = r.uniform(0, 1);
  if (n == 1 || pick < 0.25) {
    *kind = "corner";
    return shape[static_cast<std::size_t>(r.integer(0, n - 1))];
  }
  if (n == 2 || pick < 0.30) {
    *kind = "edge";  // midpoint of two points; may round off the segment (then out of domain)
    const Vec2 a = shape[static_cast<std::size_t>(r.integer(0, n - 1))];
    const Vec2 b = shape[static_cast<std::size_t>(r.integer(0, n - 1))];
    return to_float((static_cast<double>(a.x) + b.x) / 2, (static_cast<double>(a.y) + b.y) / 2);
  }
  *kind = "inside";
  double wx = 0;
  double wy = 0;
  double total = 0;
  for (int k = 0; k < 3; ++k) {
    const Vec2 p = shape[static_cast<std::size_t>(r.integer(0, n - 1))];
    const double w = r.uniform(0.1, 1.0);
    wx += w * p.x;
    wy += w * p.y;
    total += w;
  }
  return to_float(wx / total, wy / total);
}

/// Whether the float table's last slope is not below the one before (the core's exact test).
bool last_slope_convex(const std::vector<BrakingMeasurement>& t) {
  const std::size_t j = t.size() - 1;
  const long double v1 = t[j].v, s1 = t[j].s;
  const long double v0 = j > 0 ? t[j - 1].v : 0.0f, s0 = j > 0 ? t[j - 1].s : 0.0f;
  const long double vp = j > 1 ? t[j - 2].v : 0.0f, sp = j > 1 ? t[j - 2].s : 0.0f;
  return j == 0 || (s1 - s0) * (v0 - vp) >= (s0 - sp) * (v1 - v0);
}

std::vector<BrakingMeasurement> random_table(Random& r) {
  const int m = r.integer(1, 9);
  // 3 % of tables keep straight pieces (equal slopes) as rounded: convex or not only by a float
  // ulp, the boundary of the domain. The others are nudged up by ulps until convex in float.
  const bool raw = r.chance(0.03);
  std::vector<BrakingMeasurement> table;
  double v = r.uniform(0.2, 2.0);
  double s = r.uniform(0.05, 0.8) * v;  // tau_1 = s_1 / v_1
  double slope = s / v;
  table.push_back({static_cast<float>(v), static_cast<float>(s)});
  for (int j = 1; j < m; ++j) {
    const double nv = v + r.uniform(0.1, 1.5);
    if (nv > 30) {
      break;
    }
    if (!raw || !r.chance(0.5)) {
      slope = slope * (1 + r.uniform(0, 1.0)) + r.uniform(0, 0.3);
    }
    s += slope * (nv - v);
    v = nv;
    if (s > 1000) {
      break;
    }
    table.push_back({static_cast<float>(v), static_cast<float>(s)});
    while (!raw && !last_slope_convex(table)) {
      table.back().s = std::nextafter(table.back().s, 2000.0f);
    }
    s = table.back().s;
  }
  return table;
}

double max_radius(const std::vector<Vec2>& shape) {
  double d = 0;
  for (const Vec2& p : shape) {
    d = std::max(d, std::hypot(static_cast<double>(p.x), static_cast<double>(p.y)));
  }
  return d;
}

VelocityBox random_box(Random& r, double vm, double d, std::string* kind) {
  const double u_target = 1.4 * vm;  // stay inside 1.5 v_m, the table's reach
  const auto w_room = [&](double v_abs) {
    const double room = std::sqrt(std::max(0.0, u_target * u_target - v_abs * v_abs));
    return std::min(20.0, d > 0 ? room / d : 20.0);
  };
  const auto sorted = [](double a, double b) {
    return std::pair<float, float>{static_cast<float>(std::min(a, b)), static_cast<float>(std::max(a, b))};
  };
  const double e = 0.02;
  const double pick = r.uniform(0, 1);
  double v0 = 0;
  double v1 = 0;
  double w0 = 0;
  double w1 = 0;
  if (pick < 0.35 || (pick >= 0.70 && pick < 0.85)) {
    const bool reverse = pick >= 0.70;
    *kind = reverse ? "reverse" : "encoder";
    const double v = reverse ? -r.uniform(0.05, 1.2 * vm) : r.uniform(0.05, 1.3 * vm);
    const double track = r.uniform(0.3, 1.2);
    const double w = w_room(1.02 * std::fabs(v)) * r.uniform(-0.7, 0.7);
    v0 = v * (1 - e);
    v1 = v * (1 + e);
    w0 = w - 2 * e * std::fabs(v) / track;
    w1 = w + 2 * e * std::fabs(v) / track;
  } else if (pick < 0.55) {
    *kind = "wide";
    const double a = r.uniform(-vm, 1.3 * vm);
    const double b = r.uniform(-vm, 1.3 * vm);
    v0 = std::min(a, b);
    v1 = std::max(a, b);
    const double room = 0.95 * w_room(std::max(std::fabs(v0), std::fabs(v1)));
    w0 = r.uniform(-room, room);
    w1 = r.uniform(-room, room);
  } else if (pick < 0.70) {
    *kind = "spin";
    const double v = r.uniform(0, 0.02);
    v0 = -v;
    v1 = v;
    const double w = w_room(0.02) * r.uniform(0.1, 0.9) * (r.chance(0.5) ? 1 : -1);
    w0 = w * 0.95;
    w1 = w * 1.05;
  } else if (pick < 0.95) {
    *kind = "standstill";
    const double t = r.chance(0.5) ? 0.0 : r.uniform(0, 0.001);
    v0 = -t;
    v1 = t;
    w0 = -t;
    w1 = t;
  } else {
    *kind = "near_limit";  // u up to 1.49 v_m: the cubic extrapolation
    v1 = r.uniform(1.40, 1.49) * vm;
    v0 = v1 * (1 - 2 * e);
    w0 = -0.01;
    w1 = 0.01;
  }
  const auto [va, vb] = sorted(v0, v1);
  const auto [wa, wb] = sorted(w0, w1);
  return VelocityBox{va, vb, wa, wb};
}

/// |alpha| of BM at the velocity box's corners, in double, raised by 1 % (the estimate does not
/// need to be exact: it only steers the generator away from the arc_segments_too_few boundary).
double estimated_max_alpha(const Input& in) {
  const double d = max_radius(in.shape);
  const auto tau = [&](double u) {
    const auto& t = in.braking;
    if (u <= t[0].v) {
      return static_cast<double>(t[0].s) / t[0].v;
    }
    for (std::size_t j = 1; j < t.size(); ++j) {
      if (u <= t[j].v) {
        const double f = (u - t[j - 1].v) / (static_cast<double>(t[j].v) - t[j - 1].v);
        return (t[j - 1].s + (static_cast<double>(t[j].s) - t[j - 1].s) * f) / u;
      }
    }
    const double ratio = u / t.back().v;
    return static_cast<double>(t.back().s) / t.back().v * ratio * ratio;
  };
  double worst = 0;
  for (const float v : {in.velocity.v_min, in.velocity.v_max}) {
    for (const float w : {in.velocity.w_min, in.velocity.w_max}) {
      const double u = std::hypot(static_cast<double>(v), d * w);
      worst = std::max(worst, (tau(u) + in.latency) * std::fabs(static_cast<double>(w)));
    }
  }
  return 1.01 * worst;
}

}  // namespace

Input random_input(std::uint64_t seed) {
  Random r(seed);
  Input in;
  std::string shape_kind;
  in.shape = random_shape(r, &shape_kind);
  in.braking = random_table(r);
  in.latency = r.chance(0.1) ? 0.0f : static_cast<float>(r.uniform(0, 0.3));
  in.arc_segments = r.integer(5, 16);
  std::string scanner_kind = "none";
  in.has_scanner = r.chance(0.9);
  if (in.has_scanner) {
    const Vec2 pos = random_scanner_position(r, in.shape, &scanner_kind);
    const float pi = ScalarTraits<float>::pi();
    in.scanner.x = pos.x;
    in.scanner.y = pos.y;
    in.scanner.theta = r.chance(0.6) ? 0.0f : static_cast<float>(r.uniform(-std::numbers::pi, std::numbers::pi));
    const double fov = r.uniform(0, 1);
    if (fov < 0.5) {
      in.scanner.fov_min = -2.35619449f;
      in.scanner.fov_max = 2.35619449f;
    } else if (fov < 0.7) {
      in.scanner.fov_min = -pi;
      in.scanner.fov_max = pi;
    } else {
      const double a = r.uniform(-std::numbers::pi, std::numbers::pi - 0.05);
      in.scanner.fov_min = static_cast<float>(a);
      in.scanner.fov_max = static_cast<float>(r.uniform(a + 0.05, std::numbers::pi));
    }
    in.scanner.sectors = r.chance(0.3) ? 540 : static_cast<std::int32_t>(std::lround(r.log_uniform(1, 2048)));
    const double unit = r.uniform(0, 1);
    in.scanner.unit = unit < 0.5    ? 0.001f
                      : unit < 0.65 ? 0.01f
                      : unit < 0.75 ? 0.05f
                                    : static_cast<float>(r.log_uniform(1e-4, 1));  // >= 1e-4: 2^20 units is 100 m
  }
  std::string box_kind;
  in.velocity = random_box(r, in.braking.back().v, max_radius(in.shape), &box_kind);
  // Keep |alpha| / L below pi/2 (else the core rejects with arc_segments_too_few) and the heading
  // range within one turn (else braking_angle_range_too_wide) for all but 3 % of the inputs: the
  // turn rates are scaled down until the estimated |alpha| is at most 0.9 of both L pi/2 and
  // pi (the estimate is BM at the box corners, in double, with a margin; |alpha| <= pi bounds the
  // range by 2 pi).
  if (!r.chance(0.03)) {
    const double limit = 0.9 * std::min(in.arc_segments * std::numbers::pi / 2, std::numbers::pi);
    for (int k = 0; k < 40 && estimated_max_alpha(in) > limit; ++k) {
      in.velocity.w_min *= 0.8f;
      in.velocity.w_max *= 0.8f;
    }
  }
  in.name = "random/" + std::to_string(seed) + " " + shape_kind + " n=" + std::to_string(in.shape.size()) +
            " m=" + std::to_string(in.braking.size()) + " L=" + std::to_string(in.arc_segments) +
            " scanner=" + scanner_kind + " box=" + box_kind;
  return in;
}

}  // namespace sams::reference
