// SPDX-License-Identifier: MIT
// sams_physics_check: BM-3 for the evidence (reports/evidence.py). For the vehicle file given,
// judge_bm3_vehicle over its whole velocity domain ("not judged" without physics), and the
// survey of random layouts (brake kind x layout class, BM next to BM*). Prints one JSON object.
//   sams_physics_check --config FILE [--tier fast|nightly] [--seed N]
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "config_json.hpp"
#include "judge/bm3.hpp"
#include "judge/bm3_survey.hpp"

int main(int argc, char** argv) {
  using nlohmann::json;
  std::string config_path;
  std::string tier = "fast";
  std::uint64_t seed = 20261212;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--config") config_path = argv[i + 1];
    else if (key == "--tier") tier = argv[i + 1];
    else if (key == "--seed") seed = std::stoull(argv[i + 1]);
    else {
      std::fprintf(stderr, "sams_physics_check: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  const bool nightly = tier == "nightly";
  json out;
  out["tier"] = tier;
  out["seed"] = seed;
  if (!config_path.empty()) {
    sams::cli::VehicleFile file;
    if (const auto f = sams::cli::load_vehicle_file(config_path, &file)) {
      std::fprintf(stderr, "%s\n", f->message.c_str());
      return 2;
    }
    sams::judge::Bm3Options options;
    options.seed = seed;
    if (nightly) {
      options.directions = 360;
      options.levels = 40;
      options.random = 20000;
      options.starts = 30;
    }
    const sams::judge::Bm3VehicleReport r = sams::judge::judge_bm3_vehicle(file.view(), options);
    json v;
    v["config"] = config_path;
    v["verdict"] = sams::judge::outcome_name(r.verdict.outcome);
    v["summary"] = r.verdict.summary();
    v["model"] = r.model;
    v["cases"] = r.verdict.cases;
    v["grid"] = r.grid;
    v["random"] = r.random;
    v["search"] = r.search;
    if (r.verdict.outcome != sams::judge::Outcome::not_judged) {
      v["worst_ratio"] = r.worst.ratio;
      v["worst_at"] = {r.worst.v, r.worst.w};
    } else {
      v["reason"] = r.verdict.witness;
    }
    json table = json::array();
    for (std::size_t j = 0; j < r.table_speeds.size(); ++j) {
      table.push_back({{"v", r.table_speeds[j]}, {"configured", r.configured[j]},
                       {"measured", j < r.measured.size() ? json(r.measured[j]) : json(nullptr)}});
    }
    v["table"] = table;
    v["table_covers"] = r.table_covers;
    out["vehicle"] = v;
  }
  const sams::judge::Bm3Survey s = sams::judge::run_bm3_survey(seed, nightly ? 200 : 12, nightly ? 200 : 40);
  json rows = json::array();
  for (const auto& row : s.rows) {
    rows.push_back({{"kind", row.kind}, {"layout", row.layout}, {"vehicles", row.vehicles}, {"motions", row.motions},
                    {"worst_bm", row.worst_bm}, {"worst_bm_star", row.worst_star}, {"bm_violations", row.bm_violations},
                    {"bm_star_violations", row.star_violations}, {"bm_star_refused", row.star_refused}});
  }
  out["survey"] = {{"rows", rows}, {"motions", s.motions}, {"bm_star_violations", s.star_violations},
                   {"worst_bm_star", s.worst_star}, {"worst_bm_star_vehicle", s.worst_star_vehicle}};
  // What the evidence reads: the vehicle's verdict, and the survey's BM* holding everywhere.
  const bool vehicle_judged = out.contains("vehicle") && out["vehicle"]["verdict"] != "not judged";
  out["holds"] = s.star_violations == 0 && (!vehicle_judged || out["vehicle"]["verdict"] == "pass");
  out["cases"] = s.motions + (out.contains("vehicle") ? out["vehicle"]["cases"].get<std::size_t>() : 0);
  out["worst_ratio"] = vehicle_judged ? out["vehicle"]["worst_ratio"].get<double>() : s.worst_star;
  std::cout << out.dump(1) << "\n";
  return out["holds"].get<bool>() ? 0 : 1;
}
