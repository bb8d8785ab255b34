// SPDX-License-Identifier: MIT
// `sams bench`: wall time of full cycles (steps 1*-3*) on the demo scene with a regular n-gon.
// The setup is done once before the loop, so two callgrind runs with different --cycles differ
// by exactly the cycles.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "sams/pipeline.hpp"
#include "scenes/demo_vehicle.hpp"

namespace sams::cli {
namespace {

constexpr std::array kOptions{
    OptionSpec{"n", "N", "footprint points of the regular polygon (default 8)", false},
    OptionSpec{"cycles", "C", "number of timed cycles, 0 runs none (default 1000)", false},
};

constexpr std::string_view kSummary =
    "Runs C full cycles (sams::compute_zone) of the demo vehicle with a regular N-gon footprint\n"
    "and the demo velocity box, and prints {\"n\", \"cycles\", \"median_us\", \"min_us\", \"max_us\"}\n"
    "(the times are null when C = 0).";

}  // namespace

/// The command once its options are read.
static int bench_main(const ParsedOptions& opt) {
  long long n = 8;
  long long cycles = 1000;
  // The n range is the core's to judge (shape_empty, shape_too_large); this only bounds the int.
  if (const std::string* t = opt.get("n")) {
    if (auto f = parse_int(*t, "--n", 0, 1 << 20, &n)) return report(*f);
  }
  if (const std::string* t = opt.get("cycles")) {
    if (auto f = parse_int(*t, "--cycles", 0, 10000000, &cycles)) return report(*f);
  }
  const scenes::DemoVehicle demo = scenes::demo_with_regular_polygon(static_cast<std::int32_t>(n));
  const auto vehicle = std::make_unique<Vehicle>();
  Diagnostic d;
  if (prepare_vehicle(demo.config(), vehicle.get(), &d) != Status::safe) {
    return report(core_failure(d));
  }
  const VelocityBox velocity = scenes::demo_velocity_box();
  const auto storage = std::make_unique<ZoneStorage>();
  const ZoneBuffers buffers = storage->buffers();
  std::vector<double> micros(static_cast<std::size_t>(cycles));
  Zone zone;
  for (long long i = 0; i < cycles; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const Status st = compute_zone(*vehicle, velocity, buffers, &zone, &d);
    const auto stop = std::chrono::steady_clock::now();
    if (st != Status::safe) {
      return report(core_failure(d));
    }
    micros[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::micro>(stop - start).count();
  }
  if (micros.empty()) {
    std::printf("{\"n\": %lld, \"cycles\": 0, \"median_us\": null, \"min_us\": null, \"max_us\": null}\n", n);
    return kExitOk;
  }
  // Linear-time statistics, so that the work after the loop stays small next to C cycles
  // (callgrind differencing of two --cycles counts).
  const auto [lo, hi] = std::minmax_element(micros.begin(), micros.end());
  const double min_us = *lo;
  const double max_us = *hi;
  const std::size_t mid = micros.size() / 2;
  std::nth_element(micros.begin(), micros.begin() + static_cast<std::ptrdiff_t>(mid), micros.end());
  double median = micros[mid];
  if (micros.size() % 2 == 0) {  // the lower middle is the largest of the lower half
    median = 0.5 * (median + *std::max_element(micros.begin(), micros.begin() + static_cast<std::ptrdiff_t>(mid)));
  }
  std::printf("{\"n\": %lld, \"cycles\": %lld, \"median_us\": %.3f, \"min_us\": %.3f, \"max_us\": %.3f}\n", n,
              cycles, median, min_us, max_us);
  return kExitOk;
}

int run_bench(Args args) { return run_command("bench", args, kOptions, kSummary, bench_main); }

}  // namespace sams::cli
