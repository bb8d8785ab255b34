// SPDX-License-Identifier: MIT
// The braking simulator of paper §6.2 (ground truth for BM-3 and AV-1), and the SPEC §5
// simulator vehicle file.
//
// Model. The footprint is conv(shape) with a uniform mass density. Braking keeps the curvature
// (assumption A2): from (v, w) the vehicle turns about the instantaneous centre c = (0, v/w) of C0
// (straight translation for w = 0, rotation about the origin for v = 0). Each brake sits at a point
// b_i of the robot frame and pulls against that point's velocity with a force F_i(w_i) that depends
// only on the point's speed w_i:
//   coulomb F = c, proportional F = c w, power F = c / w (c in W; a power brake that stands
//   still, at the centre of rotation, does no work), viscous F = c w^2.
// On the circle the state is one number, the angular speed W >= 0 about c; every brake point moves
// at w_i = W r_i with lever r_i = |b_i - c|, and (paper eq. 72, generalised to speed-dependent forces)
//   J_c dW/dt = -G(W),  G(W) = sum_i F_i(W r_i) r_i,  dalpha/dt = sign(w) W,  s = alpha v / w,
// with J_c = m * mean over the footprint of |p - c|^2 (exact polygon area moments, paper eq. 71), or
// from the vehicle's own J about the origin and mass centre (`explicit_moments`, parallel axes).
// Straight braking is the same equation with levers 1 and J = m (the coordinate is s).
//
// Integration. The forces depend on the speed only (A3d), so W decreases strictly while the vehicle
// moves and the ODE can be integrated with the speed as independent variable:
//   dq/dW = J W / G(W),  q = alpha (or s), from W = W0 down to W = 0.
// The standstill is then the end of the integration interval, located exactly (no event search),
// also for proportional brakes, whose time to standstill is infinite while their distance is
// finite. The variable is W = W0 y^2 (y in [0, 1]; it grades the steps towards the standstill,
// where a small Coulomb part under large viscous forces puts the integrand's peak), and the interval
// is integrated with RK4 steps
// (for a right-hand side free of q, RK4 is Simpson's rule) of equal size. The number of steps is
// doubled until halving the step changes the stop displacement of every footprint point by less
// than `SimOptions::halving_tolerance` (1e-10 m by default; BM-3 asks for 1e-6 m); the result is the
// finer one, and `StopResult::halving_change` is that last change. A time-domain RK4 integration
// with an event-located final step (`simulate_stop_in_time`) cross-checks the change of variables.
//
// Power brakes: F = c / w diverges as w -> 0, but its power c does not, and the speed-domain
// integrand (J W / G(W) with G ~ c / W) is smooth: no cap is needed. Only the time-domain
// cross-check caps the force at c / kPowerCreepSpeed (its RK4 stages evaluate G at W = 0), which
// moves a stop by m w_c^3 / (6 c) (8e-9 m for 80 kg, 200 W).
//
// Viscous brakes alone never stop the vehicle: G ~ W^2 makes the distance diverge logarithmically.
// The simulator reports `never_stops` for them (and whenever no brake of another kind has a
// lever, e.g. a spin about a single brake). A vehicle with viscous brakes plus any other kind stops.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sams/status.hpp"
#include "sams/types.hpp"

namespace sams::sim {

/// The core's brake kinds (sams/types.hpp): one enumeration for the vehicle file and the simulator.
using BrakeKind = sams::BrakeKind;

[[nodiscard]] const char* brake_kind_name(BrakeKind kind);

/// The time-domain cross-check caps a power brake's force c / w at c / kPowerCreepSpeed.
inline constexpr double kPowerCreepSpeed = 0.01;

struct Brake {
  double x = 0;  ///< position in the robot frame C0, m
  double y = 0;
  BrakeKind kind = BrakeKind::coulomb;
  double c = 0;  ///< N, N s/m, W or N s^2/m^2 by kind
};

/// The simulator vehicle file of SPEC §5. The shape is float32 (the core's footprint, so that the
/// simulator and the core see the same polygon); the simulator evaluates it in double.
struct SimVehicle {
  std::vector<Vec2> shape;
  double mass = 0;   ///< kg
  double v_max = 0;  ///< m/s; the default table speeds are v_max / 2 and v_max
  std::vector<Brake> brakes;
  /// The mass distribution: uniform density over conv(shape) unless `explicit_moments`, in which
  /// case J about C0's origin and the mass centre are these (a zone file's `physics`).
  bool explicit_moments = false;
  double inertia = 0;  ///< kg m^2 about the reference point
  double cx = 0;       ///< mass centre, m
  double cy = 0;
};

/// Force of one brake at point speed w >= 0.
[[nodiscard]] double brake_force(const Brake& brake, double w);

/// Exact area moments of conv(shape): area, centroid, mean of x^2 and of y^2 over the area.
struct Footprint {
  std::vector<Vec2T<double>> hull;  ///< counter-clockwise, no collinear vertices
  double area = 0;
  double cx = 0;
  double cy = 0;
  double mean_xx = 0;  ///< (1/A) integral x^2 dA
  double mean_yy = 0;  ///< (1/A) integral y^2 dA
  double max_radius = 0;  ///< D = max_i |R_i|

  /// J about (px, py) for mass m: m * mean |p - (px, py)|^2.
  [[nodiscard]] double inertia_about(double mass, double px, double py) const;
};

/// conv(shape) and its moments; area 0 (fewer than three non-collinear points) gives area = 0.
[[nodiscard]] Footprint footprint_of(std::span<const Vec2> shape);

enum class SimStatus : std::uint8_t {
  ok,
  never_stops,    ///< no brake of kind coulomb, proportional or power has a lever > 0
  not_converged,  ///< step halving did not reach the tolerance within the step budget
  bad_vehicle,    ///< degenerate footprint, non-positive mass, a non-finite number
};

[[nodiscard]] const char* sim_status_name(SimStatus status);

struct SimOptions {
  double halving_tolerance = 1e-10;  ///< m, on the stop displacement of any footprint point
  std::int64_t max_steps = std::int64_t{1} << 22;  ///< per integration piece
  std::int64_t fixed_steps = 0;  ///< > 0: exactly this many RK4 steps per piece, no halving loop
};

/// A simulated stop (no latency): the braking configuration (s, alpha) at standstill.
struct StopResult {
  SimStatus status = SimStatus::ok;
  double s = 0;
  double alpha = 0;
  double centre_y = 0;        ///< v / w (0 for a spin; unused for straight braking)
  bool straight = false;      ///< w == 0
  double inertia = 0;         ///< J_c (kg m^2), or the mass for straight braking
  double lever_bound = 1;     ///< max_i |R_i - c| (1 for straight): stop displacement per unit of q
  double halving_change = 0;  ///< m: how much the last halving of the step moved the stop
  std::int64_t steps = 0;     ///< RK4 steps of the result (all pieces)
  double time = 0;            ///< time to standstill, s (infinite with proportional brakes only)
};

/// Brakes from (v, w) and returns the stop. v, w finite; (0, 0) is a stop of (0, 0).
[[nodiscard]] StopResult simulate_stop(const SimVehicle& vehicle, double v, double w,
                                       const SimOptions& options = {});

/// The same stop by RK4 in time with `steps` equal steps of the time to standstill and an
/// event-located final step (bisection on the step length at which the speed reaches 0). Only for
/// vehicles that stop in finite time (a coulomb or power brake with a lever); else never_stops.
[[nodiscard]] StopResult simulate_stop_in_time(const SimVehicle& vehicle, double v, double w,
                                               std::int64_t steps);

/// A straight braking table "measured on a test track" in this simulator: brake from (v_j, 0).
struct MeasuredTable {
  SimStatus status = SimStatus::ok;
  std::vector<double> v;  ///< the speeds, each a float32 value
  std::vector<double> s;  ///< simulated distances (double)
  /// The table as the float32 core gets it: v_j, and s_j rounded up to float32 (a measurement is
  /// recorded conservatively). If rounding alone breaks the core's exact convexity check (a linear
  /// table: proportional brakes), entries are raised one ulp at a time, at most 32 ulps (2e-6
  /// relative) each, never lowered; a table that needs more (viscous braking) is left as measured,
  /// so that the core rejects it. Raising only enlarges BM: it cannot hide a BM-3 violation larger
  /// than 2e-6 relative.
  std::vector<BrakingMeasurement> core;
};

/// Speeds v_max / 2 and v_max, rounded to float32.
[[nodiscard]] std::vector<double> default_table_speeds(const SimVehicle& vehicle);

/// m equally spaced speeds j v_max / m, j = 1 .. m, rounded to float32.
[[nodiscard]] std::vector<double> equally_spaced_speeds(const SimVehicle& vehicle, int m);

[[nodiscard]] MeasuredTable measure_table(const SimVehicle& vehicle, std::span<const double> speeds,
                                          const SimOptions& options = {});

/// BM from a measured table by the float32 core (latency 0, the vehicle's footprint, L = 8):
/// `point` is sams::braking_model(v, w), `box` is sams::braking_model_interval on the point box
/// (v, v) x (w, w), an outward-rounded enclosure of the exact BM (what the zone is built from).
struct CoreBm {
  Status status = Status::safe;
  Diagnostic diagnostic{};
  BrakingConfig point{};
  BrakingBox box{};
};

/// Which step 1 the core runs: the paper's BM, or BM* from the vehicle's physics.
enum class Model : std::uint8_t { paper, star };

/// The vehicle with every number the core takes as float32 rounded to it (the inertia upwards)
/// and its moments explicit: the core and the simulator then see the same vehicle.
[[nodiscard]] SimVehicle float_vehicle(const SimVehicle& vehicle);

/// The core's physics of `vehicle` (of float_vehicle(vehicle)); config() points into it.
struct CorePhysics {
  std::vector<sams::Brake> brakes;
  float mass = 0;
  float inertia = 0;
  Vec2 centroid{};
  [[nodiscard]] PhysicsConfig config() const;
};
[[nodiscard]] CorePhysics core_physics(const SimVehicle& vehicle);

[[nodiscard]] CoreBm core_braking_model(const SimVehicle& vehicle, std::span<const BrakingMeasurement> table,
                                        float v, float w, Model model = Model::paper);

/// One BM-3 comparison: the simulated stop against the core's enclosure of BM.
struct Bm3Check {
  SimStatus sim_status = SimStatus::ok;
  Status core_status = Status::safe;  ///< of the table (prepare_vehicle) or of the BM
  StopResult stop{};
  CoreBm bm{};
  /// |s_sim| / |s_BM| and |alpha_sim| / |alpha_BM| against the enclosure's bound on the side of the
  /// motion's sign (0 when both are 0; +inf when BM is 0 and the simulation is not).
  double s_ratio = 0;
  double alpha_ratio = 0;
  bool signs_agree = true;
  /// s_sim <= s_BM and |alpha_sim| <= |alpha_BM| with the same signs (only meaningful when both
  /// statuses are ok/safe).
  bool holds = true;
  [[nodiscard]] double worst_ratio() const { return s_ratio > alpha_ratio ? s_ratio : alpha_ratio; }
};

/// Simulates (v, w) and compares with BM of `table` (measured beforehand in the same simulator).
/// With Model::star the simulated vehicle is float_vehicle(vehicle) and the table should be
/// measured on it too.
[[nodiscard]] Bm3Check check_bm3(const SimVehicle& vehicle, std::span<const BrakingMeasurement> table, float v,
                                 float w, const SimOptions& options = {}, Model model = Model::paper);

/// A rejected vehicle file: a status name (the JSON `status` of `sams simulate`) and one sentence.
struct FileError {
  std::string status;
  std::string message;
};

/// Parses a simulator vehicle file (SPEC §5). Unknown and duplicate fields are rejected; `origin`
/// names the file in messages.
[[nodiscard]] std::optional<FileError> parse_vehicle_json(std::string_view text, const std::string& origin,
                                                          SimVehicle* out);
[[nodiscard]] std::optional<FileError> load_vehicle_file(const std::string& path, SimVehicle* out);

/// The vehicle as a SPEC §5 simulator vehicle file (doubles with 17 digits, shape with 9).
[[nodiscard]] std::string vehicle_json(const SimVehicle& vehicle);

}  // namespace sams::sim
