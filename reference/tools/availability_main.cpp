// SPDX-License-Identifier: MIT
// sams_availability: the AV-1 study (paper Fig. 17-19, 23, 24) as JSON.
//   sams_availability [--vehicle FILE] [--name NAME] [--out FILE] [--track M] [--error E]
//                     [--w-max W] [--fast]
// Without --vehicle: the demo AGV of scenes/sim_demo.json (0.7 x 0.6 m, 80 kg, 2 x 120 N Coulomb
// brakes on the axle, v_max 2.5 m/s). --fast: a 6 x 4 grid (for the smoke test).
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "reference/availability.hpp"

int main(int argc, char** argv) {
  using namespace sams::sim;
  SimVehicle vehicle;
  vehicle.shape = {{0.45f, 0.3f}, {-0.25f, 0.3f}, {-0.25f, -0.3f}, {0.45f, -0.3f}};
  vehicle.mass = 80.0;
  vehicle.v_max = 2.5;
  vehicle.brakes = {{0.0, 0.25, BrakeKind::coulomb, 120.0}, {0.0, -0.25, BrakeKind::coulomb, 120.0}};
  AvailabilitySetup setup;
  std::string out;
  double w_max = 1.5;
  bool fast = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--vehicle" && has_value) {
      if (auto e = load_vehicle_file(argv[++i], &vehicle)) {
        std::fprintf(stderr, "%s\n", e->message.c_str());
        return 2;
      }
      setup.vehicle_name = argv[i];
    } else if (a == "--name" && has_value) {
      setup.vehicle_name = argv[++i];
    } else if (a == "--out" && has_value) {
      out = argv[++i];
    } else if (a == "--track" && has_value) {
      setup.track_width = std::stod(argv[++i]);
    } else if (a == "--error" && has_value) {
      setup.encoder_error = std::stod(argv[++i]);
    } else if (a == "--w-max" && has_value) {
      w_max = std::stod(argv[++i]);
    } else if (a == "--fast") {
      fast = true;
    } else {
      std::fprintf(stderr, "usage: sams_availability [--vehicle FILE] [--name NAME] [--out FILE] [--track M] "
                           "[--error E] [--w-max W] [--fast]\n");
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  const int nv = fast ? 5 : 25, nw = fast ? 3 : 15;
  for (int i = 0; i <= nv; ++i) setup.v_grid.push_back(vehicle.v_max * i / nv);
  for (int j = 0; j <= nw; ++j) setup.w_grid.push_back(w_max * j / nw);
  const std::string json = availability_json(vehicle, setup);
  if (out.empty()) {
    std::fputs(json.c_str(), stdout);
    std::fputs("\n", stdout);
  } else {
    std::ofstream(out) << json << "\n";
  }
  return 0;
}
