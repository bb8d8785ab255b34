// SPDX-License-Identifier: MIT
// EXP-1: the file `sams export --format nav2` writes, read with yaml-cpp as Nav2 reads its
// parameters, every sub-polygon judged against its band's zone recomputed by the core; and the
// judge shown to fail on polygons that do not contain the zone or exceed the stated excess.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "export_bands.hpp"
#include "export_polygon.hpp"
#include "judge/exp1.hpp"

namespace sams::cli {
namespace {

using oracle::P2;
using oracle::Real;
using judge::judge_exp1;

constexpr double kStatedExcess = 0.01;  // sams export's default --max-excess

std::vector<P2> as_points(std::span<const Vec2> v) {
  std::vector<P2> out;
  for (const Vec2& p : v) {
    out.push_back(P2{p.x, p.y});
  }
  return out;
}

struct Demo {
  VehicleFile file;
  BandZones zones;
  Demo() {
    const auto f = load_vehicle_file(std::string(SAMS_SOURCE_DIR) + "/scenes/demo.json", &file);
    EXPECT_FALSE(f.has_value()) << (f ? f->message : "");
    const auto g = zones.prepare(file);
    EXPECT_FALSE(g.has_value()) << (g ? g->message : "");
  }
  BandZone zone(float v0, float v1, float w0, float w1) {
    BandZone z;
    const auto f = zones.zone(Band{v0, v1, "v"}, Band{w0, w1, "w"}, &z);
    EXPECT_FALSE(f.has_value()) << (f ? f->message : "");
    return z;
  }
};

struct FileVerdicts {
  std::size_t passed = 0;
  std::size_t failed = 0;
  Real largest_excess = 0;
  std::string largest_at;
};

// Writes the demo's Nav2 file with `env` (a test hook or nothing), reads it as Nav2 does and
// judges every sub-polygon against its band's zone recomputed by the core.
void judge_demo_file(const std::string& env, FileVerdicts* result) {
  const std::string out = std::string(SAMS_BINARY_DIR) + "/export_test_demo" + (env.empty() ? "" : "_broken") + ".yaml";
  const std::string cmd = env + std::string(SAMS_EXE) + " export --format nav2 --config " + SAMS_SOURCE_DIR +
                          "/scenes/demo.json --v-bands 0:0.5,0.5:1,1:1.5,1.5:2,-0.5:0 --w-bands -1:-0.2,-0.2:0.2,0.2:1"
                          " --out " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const YAML::Node root = YAML::LoadFile(out);
  const YAML::Node params = root["collision_monitor"]["ros__parameters"];
  ASSERT_TRUE(params.IsMap());
  const auto polygons = params["polygons"].as<std::vector<std::string>>();
  ASSERT_EQ(polygons.size(), 1u);
  const YAML::Node vp = params[polygons[0]];
  EXPECT_EQ(vp["type"].as<std::string>(), "velocity_polygon");
  EXPECT_EQ(vp["action_type"].as<std::string>(), "stop");
  EXPECT_FALSE(vp["holonomic"].as<bool>());
  const auto names = vp["velocity_polygons"].as<std::vector<std::string>>();
  ASSERT_EQ(names.size(), 15u);  // 5 v bands x 3 w bands, none silently missing

  Demo demo;
  std::vector<std::array<double, 4>> seen;
  for (const std::string& name : names) {
    const YAML::Node sub = vp[name];
    ASSERT_TRUE(sub.IsMap()) << name;
    // Nav2 reads `points` as a string "[[x, y], ...]"; here it is read as YAML flow sequences.
    const YAML::Node pts = YAML::Load(sub["points"].as<std::string>());
    std::vector<P2> polygon;
    for (const YAML::Node& p : pts) {
      ASSERT_EQ(p.size(), 2u) << name;
      polygon.push_back(P2{p[0].as<double>(), p[1].as<double>()});
    }
    const std::array band{sub["linear_min"].as<double>(), sub["linear_max"].as<double>(), sub["theta_min"].as<double>(),
                          sub["theta_max"].as<double>()};
    seen.push_back(band);
    // The bands are written as the exact floats the core used: read back, they are those floats.
    for (const double b : band) {
      EXPECT_EQ(static_cast<double>(static_cast<float>(b)), b) << name;
    }
    const BandZone zone = demo.zone(static_cast<float>(band[0]), static_cast<float>(band[1]),
                                    static_cast<float>(band[2]), static_cast<float>(band[3]));
    Real excess = 0;
    const judge::Verdict v = judge_exp1(as_points(zone.points), zone.q, polygon, kStatedExcess, &excess);
    ++(v.passed() ? result->passed : result->failed);
    if (!v.passed()) {
      std::printf("%s: %s\n", name.c_str(), v.summary().c_str());
    }
    if (excess > result->largest_excess) {
      result->largest_excess = excess;
      result->largest_at = name + " (" + v.summary() + ")";
    }
  }
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(std::unique(seen.begin(), seen.end()), seen.end()) << "a band written twice";
}

// REQ: EXP-1
TEST(Export, DemoNav2FileContainsEveryBandsZone) {
  FileVerdicts r;
  judge_demo_file("", &r);
  EXPECT_EQ(r.passed, 15u);
  EXPECT_EQ(r.failed, 0u);
  std::printf("EXP-1 demo: %zu sub-polygons judged, largest excess %.9g m (stated %.9g m) at %s\n", r.passed + r.failed,
              static_cast<double>(r.largest_excess), kStatedExcess, r.largest_at.c_str());
}

// REQ: EXP-1
TEST(Export, BrokenExporterFailsTheSameJudgement) {
  FileVerdicts r;
  judge_demo_file("SAMS_EXPORT_BREAK=chords ", &r);  // the hull of W: arcs as chords, q ignored
  EXPECT_EQ(r.passed, 0u);
  EXPECT_EQ(r.failed, 15u);
}

// REQ: EXP-1
TEST(Export, JudgeFailsTheHullWithoutItsBuffer) {
  Demo demo;
  for (const auto& band : {std::array{0.f, 0.5f, -0.2f, 0.2f}, std::array{1.5f, 2.f, 0.2f, 1.f}}) {
    const BandZone zone = demo.zone(band[0], band[1], band[2], band[3]);
    // The broken exporter: arcs replaced by chords through the hull vertices, q ignored.
    const judge::Verdict v = judge_exp1(as_points(zone.points), zone.q, as_points(zone.hull), kStatedExcess);
    EXPECT_TRUE(v.failed()) << v.summary();
    EXPECT_GT(v.worst, 0.99 * static_cast<double>(zone.q)) << v.summary();  // a hull vertex short by q
  }
}

// REQ: EXP-1
TEST(Export, JudgeFailsChordsTooShortAndExcessBeyondTheStated) {
  Demo demo;
  const BandZone zone = demo.zone(1.f, 1.5f, -0.2f, 0.2f);
  const std::vector<P2> w = as_points(zone.points);
  ExportPolygon good;
  ASSERT_FALSE(outward_polygon(zone.hull, zone.q, kStatedExcess, &good).has_value());
  EXPECT_TRUE(judge_exp1(w, zone.q, good.points, kStatedExcess).passed());
  // Chords of the circle q (vertices on it, not outside): the arcs between them stick out.
  ExportPolygon chords;
  ASSERT_FALSE(outward_polygon(zone.hull, zone.q * 0.999f, kStatedExcess, &chords).has_value());
  EXPECT_TRUE(judge_exp1(w, zone.q, chords.points, kStatedExcess).failed());
  // A coarse polygon judged against a tighter statement than it was built for.
  ExportPolygon coarse;
  ASSERT_FALSE(outward_polygon(zone.hull, zone.q, 0.05, &coarse).has_value());
  Real excess = 0;
  EXPECT_TRUE(judge_exp1(w, zone.q, coarse.points, 0.05, &excess).passed());
  EXPECT_TRUE(judge_exp1(w, zone.q, coarse.points, static_cast<double>(excess) / 2).failed());
  // Clockwise: the same points reversed are not a counter-clockwise convex polygon.
  std::vector<P2> reversed(good.points.rbegin(), good.points.rend());
  EXPECT_TRUE(judge_exp1(w, zone.q, reversed, kStatedExcess).failed());
}

// REQ: EXP-1
TEST(Export, DegenerateHullsAndTightExcess) {
  // One point (a full turn of arc), two points (two half turns), a thin triangle (sharp vertices),
  // each with a tight and a loose excess.
  const std::vector<std::vector<Vec2>> hulls{{{1.f, 2.f}}, {{0.f, 0.f}, {3.f, 1.f}}, {{0.f, 0.f}, {5.f, 0.f}, {0.f, 0.01f}}};
  for (const auto& hull : hulls) {
    for (const double excess : {1e-4, 0.01, 0.5}) {
      ExportPolygon poly;
      ASSERT_FALSE(outward_polygon(hull, 0.25f, excess, &poly).has_value());
      EXPECT_LE(static_cast<double>(poly.excess), excess);
      const judge::Verdict v = judge_exp1(as_points(hull), 0.25f, poly.points, excess);
      EXPECT_TRUE(v.passed()) << hull.size() << " points, excess " << excess << ": " << v.summary();
    }
  }
  ExportPolygon poly;
  EXPECT_TRUE(outward_polygon(hulls[0], 0.25f, 1e-7, &poly).has_value());  // below kMinExportExcess
}

std::string run(const std::string& args) {
  const std::string cmd = std::string(SAMS_EXE) + " export --config " + SAMS_SOURCE_DIR + "/scenes/demo.json " + args +
                          " 2>/dev/null";
  std::string out;
  if (FILE* pipe = popen(cmd.c_str(), "r")) {
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) {
      out.append(buf, n);
    }
    pclose(pipe);
  }
  return out;
}

// REQ: EXP-1 IN-1
TEST(Export, BandOutsideTheDomainIsNamedNotSkipped) {
  const std::string out = run("--format nav2 --v-bands 0:1,1:31 --w-bands -0.2:0.2");
  EXPECT_NE(out.find("\"status\": \"speed_out_of_range\""), std::string::npos) << out;
  EXPECT_NE(out.find("band v 1:31 x w -0.2:0.2"), std::string::npos) << out;
  EXPECT_EQ(out.find("velocity_polygons"), std::string::npos) << out;
}

// REQ: EXP-1 SC-1
TEST(Export, CsvIsTheCoresScanPerBand) {
  const std::string out = run("--format csv --v-bands 0:0.5,1.5:2 --w-bands -0.2:0.2");
  Demo demo;
  const ScannerConfig& s = demo.zones.vehicle().scanner.config;
  std::size_t row = 0;
  std::size_t pos = out.find('\n') + 1;  // after the header
  for (const float v0 : {0.f, 1.5f}) {
    const BandZone zone = demo.zone(v0, v0 + 0.5f, -0.2f, 0.2f);
    ASSERT_EQ(zone.scan.size(), static_cast<std::size_t>(s.sectors));
    for (std::size_t j = 0; j < zone.scan.size(); ++j, ++row) {
      const std::size_t end = out.find('\n', pos);
      ASSERT_NE(end, std::string::npos) << "row " << row;
      const std::string line = out.substr(pos, end - pos);
      pos = end + 1;
      // band,v_min,v_max,w_min,w_max,sector,angle_start,angle_end,d,distance
      std::vector<std::string> cells;
      for (std::size_t a = 0, b; a <= line.size(); a = b + 1) {
        b = std::min(line.find(',', a), line.size());
        cells.push_back(line.substr(a, b - a));
      }
      ASSERT_EQ(cells.size(), 10u) << line;
      EXPECT_EQ(std::stoul(cells[5]), j) << line;
      EXPECT_EQ(std::stol(cells[8]), zone.scan[j]) << line;
      const double delta = (static_cast<double>(s.fov_max) - static_cast<double>(s.fov_min)) / s.sectors;
      EXPECT_NEAR(std::stod(cells[6]), static_cast<double>(s.fov_min) + static_cast<double>(j) * delta, 1e-9) << line;
      EXPECT_NEAR(std::stod(cells[9]), zone.scan[j] * static_cast<double>(s.unit), 1e-9) << line;
    }
  }
  EXPECT_EQ(pos, out.size());
}

}  // namespace
}  // namespace sams::cli
