// SPDX-License-Identifier: MIT
// The numerical-error survey of the evidence report (NUM-1, NUM-2): the float32 core against the
// MPFR reference on the demo boxes and N seeded random inputs from the domain. Writes JSON: the
// inputs compared and refused, the worst normalised error per output kind with its input, a
// histogram of every normalised error (log10 bins), and NUM-2's smallest margin.
// With --oracles K, the first K compared inputs also go through every oracle (reference/
// oracle_suite.hpp), and the survey records each requirement's worst margin: BM-2, SZ-1, SZ-2,
// SZ-3 as the largest excess beyond the zone or box (<= 0 holds), SC-1 as the largest shortfall
// and the largest excess over 0.2 % + 1 unit, in units (<= 0 holds).
//   sams_num_survey [--random N] [--seed S] [--oracles K] > survey.json
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "judge/num1.hpp"
#include "reference/inputs.hpp"
#include "judge/suite.hpp"

namespace {

using sams::judge::Comparison;
using sams::reference::Input;

struct Worst {
  double error = 0;
  std::string where;
  std::string input;
};

// log10 bins from 1e-9 to 1e1 of the normalised error (1 = the bound), plus a zero bin.
constexpr int kBins = 20;
int bin_of(double e) {
  if (!(e > 0)) return 0;
  const int b = static_cast<int>(std::floor((std::log10(e) + 9.0) * 2.0)) + 1;
  return std::clamp(b, 1, kBins);
}

}  // namespace

int main(int argc, char** argv) {
  int random = 1000;
  int oracles = 0;
  std::uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--random") == 0) random = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--seed") == 0) seed = std::strtoull(argv[i + 1], nullptr, 10);
    if (std::strcmp(argv[i], "--oracles") == 0) oracles = std::atoi(argv[i + 1]);
  }
  std::vector<Input> inputs = sams::reference::demo_inputs();
  for (int i = 0; i < random; ++i) inputs.push_back(sams::reference::random_input(seed * 1000003ULL + static_cast<std::uint64_t>(i)));
  std::map<std::string, Worst> worst;  // "points", "scan", "q", "s", "alpha"
  std::vector<long> histogram(kBins + 1, 0);
  std::map<std::string, int> refused;
  int compared = 0, num1_fail = 0, num2_fail = 0;
  double num2_margin = 1e300;
  std::string num2_margin_input;
  std::vector<std::string> failures;
  std::map<std::string, Worst> margins;  // requirement -> largest excess (<= 0 holds)
  int oracle_runs = 0, oracle_failures = 0;
  const auto margin = [&](const std::string& id, double excess, const Input& in) {
    Worst& w = margins[id];
    if (w.input.empty() || excess > w.error) w = Worst{excess, in.name, in.to_json()};
  };
  const auto note = [&](const std::string& kind, double e, const std::string& where, const Input& in) {
    histogram[static_cast<std::size_t>(bin_of(e))] += 1;
    Worst& w = worst[kind];
    if (e > w.error || w.input.empty()) w = Worst{e, where, in.to_json()};
  };
  for (const Input& in : inputs) {
    const Comparison c = sams::judge::compare(in.config(), in.velocity);
    if (!c.compared) {
      refused[sams::status_name(c.status_f32)] += 1;
      if (c.status_f32 != c.status_ref) failures.push_back(in.to_json());
      continue;
    }
    ++compared;
    for (const auto& s : c.scalars) {
      const std::string n = s.name;
      note(n == "q" ? "q" : n.rfind("alpha", 0) == 0 ? "alpha" : "s", s.error, n, in);
    }
    for (std::size_t k = 0; k < c.point_errors.size(); ++k) {
      for (int a = 0; a < 2; ++a) note("points", c.point_errors[k][static_cast<std::size_t>(a)], "W[" + std::to_string(k) + (a ? "].y" : "].x"), in);
    }
    for (std::size_t j = 0; j < c.scan_errors.size(); ++j) note("scan", c.scan_errors[j], "d[" + std::to_string(j) + "]", in);
    if (!c.num1_holds) {
      ++num1_fail;
      failures.push_back(in.to_json());
    }
    if (oracle_runs < oracles) {
      ++oracle_runs;
      const auto zone = sams::reference::core_zone_f32(in.config(), in.velocity);
      const auto ref = sams::reference::reference_zone_mpfr(in.config(), in.velocity);
      const sams::judge::SuiteReport r = sams::judge::check_zone(in.config(), in.velocity, zone, ref);
      if (!r.holds()) {
        ++oracle_failures;
        failures.push_back(in.to_json());
      }
      margin("BM-2", r.bm2.worst_excess, in);
      margin("SZ-1", static_cast<double>(r.sz1.worst_excess), in);
      margin("SZ-2", static_cast<double>(r.sz2.worst_excess), in);
      margin("SZ-3", static_cast<double>(r.sz3.worst_excess), in);
      if (r.has_scan) {
        margin("SC-1", r.sc1.worst, in);
      }
    }
    if (c.num2_checked) {
      if (!c.num2_holds) ++num2_fail;
      const double margin = -c.num2_worst_excess;
      if (margin < num2_margin) {
        num2_margin = margin;
        num2_margin_input = in.name;
      }
    }
  }
  nlohmann::json out;
  out["inputs"] = inputs.size();
  out["random"] = random;
  out["seed"] = seed;
  out["compared"] = compared;
  out["refused"] = refused;
  out["num1_failures"] = num1_fail;
  out["num2_failures"] = num2_fail;
  out["num2_smallest_margin_m"] = num2_margin;
  out["num2_smallest_margin_input"] = num2_margin_input;
  for (const auto& [kind, w] : worst) {
    out["worst"][kind] = {{"error", w.error}, {"where", w.where}, {"input", nlohmann::json::parse(w.input)}};
  }
  nlohmann::json bins = nlohmann::json::array();
  bins.push_back({{"from", 0}, {"to", 0}, {"count", histogram[0]}});
  for (int b = 1; b <= kBins; ++b) {
    bins.push_back({{"from", std::pow(10.0, -9.0 + (b - 1) / 2.0)}, {"to", std::pow(10.0, -9.0 + b / 2.0)},
                    {"count", histogram[static_cast<std::size_t>(b)]}});
  }
  out["histogram"] = bins;
  out["oracle_runs"] = oracle_runs;
  out["oracle_failures"] = oracle_failures;
  for (const auto& [id, w] : margins) {
    out["margins"][id] = {{"excess", w.error}, {"input", w.where}};
  }
  out["counterexamples"] = nlohmann::json::array();
  for (const auto& f : failures) out["counterexamples"].push_back(nlohmann::json::parse(f));
  std::printf("%s\n", out.dump(1).c_str());
  return num1_fail == 0 && num2_fail == 0 && oracle_failures == 0 ? 0 : 1;
}
