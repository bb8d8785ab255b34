// SPDX-License-Identifier: MIT
#include "svg.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "cli_common.hpp"
#include "sams/convex_hull.hpp"
#include "sams/safety_zone.hpp"

namespace sams::cli {
namespace {

struct P {
  double x;
  double y;
};

constexpr double kPi = 3.14159265358979323846;
constexpr int kMotionSteps = 48;
constexpr std::array<const char*, 4> kMotionColors{"#1f77b4", "#2ca02c", "#9467bd", "#8c564b"};

std::string xml_escape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t') {
          out += c;  // XML 1.0 has no other control characters
        }
    }
  }
  return out;
}

std::string fmt(const char* format, double a) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, a);
  return buffer;
}

/// World (metres, y up) to picture (pixels, y down).
class Canvas {
 public:
  Canvas(double xmin, double ymin, double xmax, double ymax) : xmin_(xmin), ymax_(ymax) {
    const double dx = std::max(xmax - xmin, 1e-9);
    const double dy = std::max(ymax - ymin, 1e-9);
    scale_ = std::min(kMaxWidth / dx, kMaxHeight / dy);
    width_ = dx * scale_;
    height_ = dy * scale_;
  }

  static constexpr double kMargin = 30.0;
  static constexpr double kTop = 50.0;  // room for the title
  static constexpr double kMaxWidth = 800.0;
  static constexpr double kMaxHeight = 600.0;

  double scale() const { return scale_; }
  double width() const { return width_; }
  double height() const { return height_; }
  double px(double x) const { return kMargin + (x - xmin_) * scale_; }
  double py(double y) const { return kTop + (ymax_ - y) * scale_; }
  std::string xy(P p) const { return fmt("%.2f", px(p.x)) + "," + fmt("%.2f", py(p.y)); }

 private:
  double xmin_;
  double ymax_;
  double scale_ = 1.0;
  double width_ = 0.0;
  double height_ = 0.0;
};

P to_p(const Vec2& v) { return {static_cast<double>(v.x), static_cast<double>(v.y)}; }

std::vector<P> footprint_hull(const std::vector<Vec2>& shape) {
  std::vector<Vec2> scratch(shape.size());
  std::vector<Vec2> hull(static_cast<std::size_t>(hull_capacity(static_cast<std::int32_t>(shape.size()))));
  std::int32_t count = 0;
  std::vector<P> out;
  if (convex_hull<float>(shape, scratch, hull, &count) == Status::safe) {
    for (std::int32_t i = 0; i < count; ++i) {
      out.push_back(to_p(hull[static_cast<std::size_t>(i)]));
    }
  }
  return out;
}

/// Outline of conv(hull) offset by q: offset edges joined by arcs of radius q at the vertices.
std::string buffer_path(const Canvas& c, std::span<const Vec2> hull, double q) {
  const std::size_t h = hull.size();
  const double r = q * c.scale();
  if (h == 1) {
    const P p = to_p(hull[0]);
    return "M" + c.xy({p.x - q, p.y}) + " A" + fmt("%.3f", r) + "," + fmt("%.3f", r) + " 0 1 1 " +
           c.xy({p.x + q, p.y}) + " A" + fmt("%.3f", r) + "," + fmt("%.3f", r) + " 0 1 1 " +
           c.xy({p.x - q, p.y}) + " Z";
  }
  std::vector<P> normal(h);  // outward normal of edge i -> i+1 (counter-clockwise hull)
  for (std::size_t i = 0; i < h; ++i) {
    const P a = to_p(hull[i]);
    const P b = to_p(hull[(i + 1) % h]);
    const double len = std::max(std::hypot(b.x - a.x, b.y - a.y), 1e-300);
    normal[i] = {(b.y - a.y) / len, -(b.x - a.x) / len};
  }
  std::string d;
  for (std::size_t i = 0; i < h; ++i) {
    const P p = to_p(hull[i]);
    const P n0 = normal[(i + h - 1) % h];
    const P n1 = normal[i];
    d += (i == 0 ? "M" : " L") + c.xy({p.x + q * n0.x, p.y + q * n0.y});
    // Counter-clockwise in the world stays counter-clockwise to the eye, which is SVG's
    // negative angle direction (its y axis points down): sweep flag 0.
    d += " A" + fmt("%.3f", r) + "," + fmt("%.3f", r) + " 0 0 0 " + c.xy({p.x + q * n1.x, p.y + q * n1.y});
  }
  return d + " Z";
}

}  // namespace

std::string render_zone_svg(const ZoneDrawing& z) {
  const VehicleFile& vf = *z.vehicle;
  const double q = z.q;
  const std::vector<P> foot = footprint_hull(vf.shape);
  const std::array<std::array<float, 2>, 4> corners{{{z.box.s_min, z.box.alpha_min},
                                                     {z.box.s_min, z.box.alpha_max},
                                                     {z.box.s_max, z.box.alpha_min},
                                                     {z.box.s_max, z.box.alpha_max}}};
  // Trajectories of the footprint vertices: T(lambda s, lambda alpha) R_i, lambda in [0, 1].
  std::array<std::vector<std::vector<P>>, 4> motion;
  for (std::size_t c = 0; c < 4; ++c) {
    for (const P& r : foot) {
      std::vector<P> line;
      for (int k = 0; k <= kMotionSteps; ++k) {
        const float lambda = static_cast<float>(k) / kMotionSteps;
        const Vec2 rv{static_cast<float>(r.x), static_cast<float>(r.y)};
        line.push_back(to_p(apply_motion(lambda * corners[c][0], lambda * corners[c][1], rv)));
      }
      motion[c].push_back(std::move(line));
    }
  }
  // Scan field: per sector, the arc at d_j * unit between the sector's boundary angles (C0).
  struct Sector {
    double r, a0, a1;
  };
  std::vector<Sector> sectors;
  const ScannerConfig& sc = vf.scanner;
  const P scanner{sc.x, sc.y};
  if (vf.has_scanner && !z.scan.empty()) {
    // As the core's rays: phi_j = fov_min + j delta in double, then rotated by theta.
    const double theta = sc.theta;
    const double fov_min = sc.fov_min;
    const double fov_max = sc.fov_max;
    const double delta = (fov_max - fov_min) / static_cast<double>(z.scan.size());
    for (std::size_t j = 0; j < z.scan.size(); ++j) {
      const double a0 = theta + fov_min + static_cast<double>(j) * delta;
      const double a1 = j + 1 == z.scan.size() ? theta + fov_max : a0 + delta;
      sectors.push_back({z.scan[j] * static_cast<double>(sc.unit), a0, a1});
    }
  }
  // Bounds of everything drawn.
  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;
  const auto grow = [&](P p, double pad) {
    xmin = std::min(xmin, p.x - pad);
    xmax = std::max(xmax, p.x + pad);
    ymin = std::min(ymin, p.y - pad);
    ymax = std::max(ymax, p.y + pad);
  };
  for (const Vec2& p : z.points) grow(to_p(p), q);
  for (const P& p : foot) grow(p, 0.0);
  for (const auto& lines : motion)
    for (const auto& line : lines)
      for (const P& p : line) grow(p, 0.0);
  for (const Sector& s : sectors) {
    for (const double a : {s.a0, 0.5 * (s.a0 + s.a1), s.a1}) {
      grow({scanner.x + s.r * std::cos(a), scanner.y + s.r * std::sin(a)}, 0.0);
    }
  }
  const double pad = 0.05 * std::max(xmax - xmin, ymax - ymin);
  const Canvas c(xmin - pad, ymin - pad, xmax + pad, ymax + pad);
  const double legend_x = Canvas::kMargin * 2 + c.width();
  const double total_w = legend_x + 260.0;
  const double total_h = std::max(Canvas::kTop + c.height() + Canvas::kMargin + 40.0, 340.0);

  std::string s;
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt("%.0f", total_w) + "\" height=\"" +
       fmt("%.0f", total_h) + "\" viewBox=\"0 0 " + fmt("%.0f", total_w) + " " + fmt("%.0f", total_h) +
       "\" font-family=\"sans-serif\" font-size=\"13\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text id=\"title\" x=\"" + fmt("%.0f", Canvas::kMargin) + "\" y=\"22\">" + xml_escape(z.title) + "</text>\n";
  char line[256];
  std::snprintf(line, sizeof line, "s = [%.6g, %.6g] m, alpha = [%.6g, %.6g] rad, q = %.6g m, K = %zu",
                static_cast<double>(z.box.s_min), static_cast<double>(z.box.s_max),
                static_cast<double>(z.box.alpha_min), static_cast<double>(z.box.alpha_max), q, z.points.size());
  s += "<text id=\"summary\" x=\"" + fmt("%.0f", Canvas::kMargin) + "\" y=\"40\" font-size=\"11\">" + line +
       "</text>\n";

  if (!sectors.empty()) {
    std::string d = "M" + c.xy(scanner);
    for (const Sector& sec : sectors) {
      const double r = sec.r * c.scale();
      d += " L" + c.xy({scanner.x + sec.r * std::cos(sec.a0), scanner.y + sec.r * std::sin(sec.a0)});
      d += " A" + fmt("%.3f", r) + "," + fmt("%.3f", r) + (sec.a1 - sec.a0 > kPi ? " 0 1 0 " : " 0 0 0 ") +
           c.xy({scanner.x + sec.r * std::cos(sec.a1), scanner.y + sec.r * std::sin(sec.a1)});
    }
    s += "<path id=\"scan-field\" d=\"" + d + " Z\" fill=\"#ffdd88\" fill-opacity=\"0.35\" stroke=\"#e6a000\" "
         "stroke-width=\"0.8\"/>\n";
  }
  s += "<path id=\"zone-buffer\" d=\"" + buffer_path(c, z.hull, q) +
       "\" fill=\"#ff9999\" fill-opacity=\"0.25\" stroke=\"#d62728\" stroke-width=\"1.5\"/>\n";
  std::string hull_points;
  for (const Vec2& p : z.hull) hull_points += c.xy(to_p(p)) + " ";
  s += "<polygon id=\"zone-hull\" points=\"" + hull_points +
       "\" fill=\"none\" stroke=\"#ff7f0e\" stroke-width=\"1.2\" stroke-dasharray=\"5,3\"/>\n";
  for (std::size_t m = 0; m < 4; ++m) {
    s += "<g id=\"motion-" + std::to_string(m) + "\" fill=\"none\" stroke=\"" + kMotionColors[m] +
         "\" stroke-width=\"1\">\n";
    for (const auto& traj : motion[m]) {
      std::string pts;
      for (const P& p : traj) pts += c.xy(p) + " ";
      s += "  <polyline points=\"" + pts + "\"/>\n";
    }
    std::string end_pose;  // the footprint where this motion stops
    for (const auto& traj : motion[m]) end_pose += c.xy(traj.back()) + " ";
    s += "  <polygon points=\"" + end_pose + "\" stroke-dasharray=\"2,2\"/>\n</g>\n";
  }
  std::string foot_points;
  for (const P& p : foot) foot_points += c.xy(p) + " ";
  s += "<polygon id=\"footprint\" points=\"" + foot_points +
       "\" fill=\"#7f7f7f\" fill-opacity=\"0.5\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
  s += "<g id=\"zone-points\" fill=\"#d62728\">\n";
  for (const Vec2& p : z.points) {
    s += "  <circle cx=\"" + fmt("%.2f", c.px(p.x)) + "\" cy=\"" + fmt("%.2f", c.py(p.y)) + "\" r=\"1.6\"/>\n";
  }
  s += "</g>\n";
  const double axis = std::max(0.1 * (xmax - xmin), 1e-6);
  s += "<g id=\"frame-c0\" stroke-width=\"1.5\"><line x1=\"" + fmt("%.2f", c.px(0)) + "\" y1=\"" +
       fmt("%.2f", c.py(0)) + "\" x2=\"" + fmt("%.2f", c.px(axis)) + "\" y2=\"" + fmt("%.2f", c.py(0)) +
       "\" stroke=\"red\"/><line x1=\"" + fmt("%.2f", c.px(0)) + "\" y1=\"" + fmt("%.2f", c.py(0)) + "\" x2=\"" +
       fmt("%.2f", c.px(0)) + "\" y2=\"" + fmt("%.2f", c.py(axis)) + "\" stroke=\"green\"/></g>\n";
  if (vf.has_scanner) {
    s += "<circle id=\"scanner\" cx=\"" + fmt("%.2f", c.px(scanner.x)) + "\" cy=\"" + fmt("%.2f", c.py(scanner.y)) +
         "\" r=\"4\" fill=\"#e6a000\" stroke=\"black\"/>\n";
  }

  // Scale bar: the largest 1, 2 or 5 x 10^k metres below a fifth of the drawing's width.
  const double raw = std::max((xmax - xmin) / 5.0, 1e-6);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double bar = decade;
  for (const double f : {2.0, 5.0}) bar = f * decade <= raw ? f * decade : bar;
  const double bx = Canvas::kMargin;
  const double by = Canvas::kTop + c.height() + 25.0;
  const double bw = bar * c.scale();
  s += "<g id=\"scale-bar\" stroke=\"black\" stroke-width=\"2\"><line x1=\"" + fmt("%.2f", bx) + "\" y1=\"" +
       fmt("%.2f", by) + "\" x2=\"" + fmt("%.2f", bx + bw) + "\" y2=\"" + fmt("%.2f", by) + "\"/><line x1=\"" +
       fmt("%.2f", bx) + "\" y1=\"" + fmt("%.2f", by - 5) + "\" x2=\"" + fmt("%.2f", bx) + "\" y2=\"" +
       fmt("%.2f", by + 5) + "\"/><line x1=\"" + fmt("%.2f", bx + bw) + "\" y1=\"" + fmt("%.2f", by - 5) +
       "\" x2=\"" + fmt("%.2f", bx + bw) + "\" y2=\"" + fmt("%.2f", by + 5) + "\"/><text x=\"" +
       fmt("%.2f", bx + bw + 8) + "\" y=\"" + fmt("%.2f", by + 4) + "\" stroke=\"none\">" + fmt("%g", bar) +
       " m</text></g>\n";

  struct Entry {
    std::string label, color, dash;
    bool fill;
  };
  std::vector<Entry> legend{{"footprint conv(R)", "#7f7f7f", "", true}};
  const std::array<const char*, 4> names{"s_min, alpha_min", "s_min, alpha_max", "s_max, alpha_min",
                                         "s_max, alpha_max"};
  for (std::size_t m = 0; m < 4; ++m) {
    legend.push_back({std::string("motion ") + names[m], kMotionColors[m], "", false});
  }
  legend.push_back({"zone points W", "#d62728", "", true});
  legend.push_back({"zone hull conv(W)", "#ff7f0e", "5,3", false});
  legend.push_back({"buffered zone A(W; q)", "#d62728", "", false});
  if (vf.has_scanner) legend.push_back({"scan field", "#e6a000", "", true});
  s += "<g id=\"legend\">\n";
  for (std::size_t i = 0; i < legend.size(); ++i) {
    const double y = Canvas::kTop + 20.0 * static_cast<double>(i);
    const Entry& e = legend[i];
    s += "  <rect x=\"" + fmt("%.0f", legend_x) + "\" y=\"" + fmt("%.0f", y) + "\" width=\"18\" height=\"10\" " +
         (e.fill ? "fill=\"" + e.color + "\" fill-opacity=\"0.6\"" : std::string("fill=\"none\"")) + " stroke=\"" +
         e.color + "\"" + (e.dash.empty() ? "" : " stroke-dasharray=\"" + e.dash + "\"") + "/>\n";
    s += "  <text x=\"" + fmt("%.0f", legend_x + 26) + "\" y=\"" + fmt("%.0f", y + 10) + "\">" + xml_escape(e.label) +
         "</text>\n";
  }
  s += "</g>\n</svg>\n";
  return s;
}

std::optional<Failure> write_zone_svg(const std::string& path, const ZoneDrawing& drawing) {
  const std::string text = render_zone_svg(drawing);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  bool ok = f != nullptr && std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int error = errno;
  if (f != nullptr) {
    ok = std::fclose(f) == 0 && ok;
  }
  if (!ok) {
    return Failure{status::kOutputUnwritable, std::string(status::kOutputUnwritable) + ": --svg " +
                                                  json_string(path) + " cannot be written: " +
                                                  std::strerror(error) + "."};
  }
  return std::nullopt;
}

}  // namespace sams::cli
