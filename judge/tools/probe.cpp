// SPDX-License-Identifier: MIT
// sams_reference_probe precision [N]   the measurement behind kReferenceDigits (N random inputs)
// sams_reference_probe cost [R]        cycle cost of float32 / double / MPFR and of one full oracle
//                                      check on the demo bench box (median of R repetitions)
// sams_reference_probe input SEED      one random input of the test suite: its JSON, NUM-1/NUM-2 and
//                                      every oracle's verdict
// sams_reference_probe check FILE      the same for an input saved as JSON (Input::to_json)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "judge/num1.hpp"
#include "reference/inputs.hpp"
#include "judge/suite.hpp"
#include "reference/reference.hpp"

namespace sams::reference {
void precision_probe(int random_inputs);
}

namespace {

using namespace sams::judge;

using namespace sams;
using namespace sams::reference;

template <class F>
double median_us(int repeats, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

int cost(int repeats) {
  const Input demo = demo_inputs()[2];  // demo/curve: the bench box of scenes/demo_vehicle.hpp
  const VehicleConfig config = demo.config();
  std::printf("cost on %s (n = %zu, L = %d, N = %d), median of %d\n", demo.name.c_str(), demo.shape.size(),
              demo.arc_segments, demo.scanner.sectors, repeats);
  const CycleCost f = measure_cycle_f32(config, demo.velocity, repeats);
  const CycleCost d = measure_cycle_double(config, demo.velocity, repeats);
  const CycleCost m = measure_cycle_mpfr(config, demo.velocity, std::max(3, repeats / 10));
  std::printf("%-34s %12s %12s\n", "", "cycle_us", "prepare_us");
  std::printf("%-34s %12.1f %12.1f\n", "float32 core", f.cycle_us, f.prepare_us);
  std::printf("%-34s %12.1f %12.1f\n", "double instantiation", d.cycle_us, d.prepare_us);
  std::printf("%-34s %12.1f %12.1f\n", "MPFR instantiation", m.cycle_us, m.prepare_us);
  const int few = std::max(3, repeats / 20);
  const double mp_call = median_us(few, [&] { (void)reference_zone_mpfr(config, demo.velocity); });
  std::printf("%-34s %12.1f\n", "reference_zone_mpfr (whole call)", mp_call);
  const double cmp = median_us(few, [&] { (void)compare(config, demo.velocity); });
  std::printf("%-34s %12.1f\n", "compare (NUM-1 + NUM-2)", cmp);
  const ReferenceZone<float> zone = core_zone_f32(config, demo.velocity);
  const ReferenceZone<Mp> ref = reference_zone_mpfr(config, demo.velocity);
  const double oracles = median_us(few, [&] { (void)judge::check_zone(config, demo.velocity, zone, ref); });
  std::printf("%-34s %12.1f\n", "oracle suite (BM-2, SZ-1/2/3, SC-1)", oracles);
  judge::SuiteOptions dense;
  dense.scan_sampling = 16;
  const double oracles_dense = median_us(few, [&] { (void)judge::check_zone(config, demo.velocity, zone, ref, dense); });
  std::printf("%-34s %12.1f\n", "  ... with SC-1 sampling 16/sector", oracles_dense);
  return 0;
}

int check(const Input& in) {
  std::printf("%s\n", in.to_json().c_str());
  const VehicleConfig config = in.config();
  const ReferenceZone<float> zone = core_zone_f32(config, in.velocity);
  const ReferenceZone<Mp> ref = reference_zone_mpfr(config, in.velocity);
  const Comparison c = compare_zones(zone, ref, config);
  std::printf("status %s / reference %s\nNUM-1 %s: worst %s = %.4g of the bound\n", status_name(zone.status),
              status_name(ref.status), c.num1_holds ? "holds" : "FAILS", c.worst_name.c_str(), c.worst_error);
  for (const ScalarError& e : c.scalars) {
    std::printf("  %-9s f32 %.9g ref %.12g error %.4g\n", e.name, e.f32, e.ref, e.error);
  }
  if (c.num2_checked) {
    std::printf("NUM-2 %s: closest approach %.3g m\n", c.num2_holds ? "holds" : "FAILS", c.num2_worst_excess);
  }
  if (zone.status != Status::safe || ref.status != Status::safe) {
    return c.num1_holds ? 0 : 1;
  }
  judge::SuiteOptions options;
  options.scan_sampling = 8;
  const judge::SuiteReport r = judge::check_zone(config, in.velocity, zone, ref, options);
  std::printf("%s", r.summary().c_str());
  return c.num1_holds && c.num2_holds && r.holds() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "precision") == 0) {
    sams::reference::precision_probe(argc >= 3 ? std::atoi(argv[2]) : 300);
    return 0;
  }
  if (argc >= 2 && std::strcmp(argv[1], "cost") == 0) {
    return cost(argc >= 3 ? std::atoi(argv[2]) : 200);
  }
  if (argc >= 3 && std::strcmp(argv[1], "input") == 0) {
    return check(random_input(std::strtoull(argv[2], nullptr, 10)));
  }
  if (argc >= 3 && std::strcmp(argv[1], "check") == 0) {
    std::FILE* f = std::fopen(argv[2], "r");
    if (f == nullptr) {
      std::fprintf(stderr, "cannot read %s\n", argv[2]);
      return 2;
    }
    std::string text;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) {
      text.append(buffer, n);
    }
    std::fclose(f);
    return check(Input::from_json(text));
  }
  std::fprintf(stderr, "usage: %s precision [random_inputs] | cost [repeats] | input SEED | check FILE\n",
               argv[0]);
  return 2;
}
