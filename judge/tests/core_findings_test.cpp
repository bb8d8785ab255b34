// SPDX-License-Identifier: MIT
// Inputs on which the core broke, or breaks, a requirement, kept as tests (corpus/README.md,
// "Findings"). A test here that fails is a finding still open; nothing is loosened to pass it.
#include <gtest/gtest.h>

#include "judge/num1.hpp"
#include "reference/inputs.hpp"
#include "reference/oracle_braking.hpp"
#include "reference/reference.hpp"

namespace sams::reference {
namespace {

using namespace sams::judge;

// F1 (BM-2, core 434e378, fixed in 6c4a163): step 1* bracketed u in double but with the float
// upper bound of D (2.4e-7 relative above the exact D) for the lower end too, so tau(u_lo) was not
// a lower bound: alpha_max = -0.498686045 < exact BM(v_min, w_max).alpha = -0.498686002.
constexpr const char* kF1 = R"({"name": "F1 BM-2 lower enclosure with the upper D", "config": {"shape": [[1.16321921, 1.65418589], [-1.50261378, -0.58986187], [-1.08721852, -0.946376681], [-0.328322977, 1.9344039], [-1.85241413, 0.203764603], [1.94219458, 0.329556286], [-1.04652882, -0.971125603], [-0.927081764, 1.74041891], [-0.0150539735, -1.26028991], [-1.57412231, 1.20333862], [1.91442382, 0.627650023], [-1.1591264, 1.60324633], [-1.10564685, -0.934706688], [-1.58691156, 1.18562257], [-1.50153446, -0.591133535]], "braking": [[0.777460515, 0.0853695646], [2.26727223, 0.572901487], [3.15141106, 1.03624105]], "latency": 0.154557884, "arc_segments": 8, "scanner": {"pose": [-0.328322977, 1.9344039, 0], "fov": [0.154593632, 2.18249106], "sectors": 540, "unit": 0.146026701}}, "v": [0.187764004, 0.195427835], "w": [-1.19610131, -1.18183208]})";

// REQ: BM-2
TEST(CoreFindings, F1_BrakingBoxEnclosesBmWithTheExactD) {
  const Input in = Input::from_json(kF1);
  const ReferenceZone<float> zone = core_zone_f32(in.config(), in.velocity);
  ASSERT_EQ(zone.status, Status::safe);
  const oracle::BrakingCoverageReport r = oracle::check_braking_box(in.config(), in.velocity, zone.box);
  EXPECT_TRUE(r.holds) << "BM(" << r.worst_v << ", " << r.worst_w << ") beyond " << r.worst_bound << " by "
                       << r.worst_excess;
}

// F2 (NUM-1, d_j; closed by refusing d_j > 2^20 units): float32 cannot give d_j within 1 unit of the reference once the extent
// is beyond ~2.5e6 units. W and q carry a few float ulps (~6e-8 relative each, and q and the box
// are rounded outward on purpose), i.e. ~4e-7 of the extent: 1 unit from ~2.5e6 units on. Both
// inputs are small vehicles with a scan unit near the domain's 1e-6 m: 5.1 m at 1.67 um (d_j off
// by 2) and 33 m at 1.55 um (off by 3). SC-1 (coverage and the 0.2 % + 1 unit excess) holds on
// both, as does every other NUM-1 output. In 1,000 random inputs every NUM-1 failure is of this
// kind (8 of 946 accepted; the largest, 397 units, is 829 m at 1.5 um).
constexpr const char* kF2a = R"({"name": "F2a NUM-1 d_j at 1.67 um", "config": {"shape": [[-0.0180083029, -0.147964612], [0.255926013, -0.147964612]], "braking": [[0.436753631, 0.0961526632], [1.62843919, 0.59517175], [1.83649504, 0.788713455], [2.43964195, 1.95504665], [2.60254192, 2.32969713], [3.4726758, 5.51456594], [4.66691017, 10.6217852]], "latency": 0, "arc_segments": 8, "scanner": {"pose": [-0.0180083029, -0.147964612, -0.629591584], "fov": [-2.3561945, 2.3561945], "sectors": 2, "unit": 1.66651671e-06}}, "v": [5.02816105, 5.23339176], "w": [3.29574633, 3.45096397]})";
constexpr const char* kF2b = R"({"name": "F2b NUM-1 d_j at 1.55 um", "config": {"shape": [[0.832937181, 0.0034655435], [0.66569984, 0.103536569], [0.61913538, 0.117843173], [-0.409872711, 0.187933937], [-0.819230914, 0.125611141], [-1.03436482, 0.0343992151], [-1.05481613, -0.0685633197], [-1.05217326, -0.0718189105], [-1.01330328, -0.104725063], [-0.952084422, -0.136685759], [-0.742600083, -0.198186964], [-0.646476686, -0.215611845], [0.311023474, -0.23025462], [0.637210846, -0.167451978], [0.75993067, -0.119166285]], "braking": [[1.11965144, 0.548168898], [1.6788367, 0.924635291], [2.5939467, 1.6694746], [2.79816914, 1.85730851], [3.55251503, 3.19244385], [4.14300585, 4.49045372], [4.9387145, 7.33024979], [5.86222839, 11.3730812]], "latency": 0.105034493, "arc_segments": 5, "scanner": {"pose": [-0.412807524, -0.0685487539, 1.79757512], "fov": [-1.96743107, -1.08479309], "sectors": 540, "unit": 1.5476777e-06}}, "v": [7.3598423, 7.66024399], "w": [-0.356565118, 0.395836562]})";

// Fixed by a domain rule: d_j beyond kMaxScanUnits = 2^20 units is refused (scan_overflow), so
// these inputs now stop the vehicle instead of answering a scan finer than float32 resolves.
void expect_refused(const char* json, Status status) {
  const Input in = Input::from_json(json);
  const ReferenceZone<float> zone = core_zone_f32(in.config(), in.velocity);
  EXPECT_EQ(zone.status, status) << in.name << ": " << status_name(zone.status);
}

// REQ: IN-1 NUM-1
TEST(CoreFindings, F2a_ScanFinerThanFloatResolutionIsRefused) { expect_refused(kF2a, Status::scan_overflow); }
// REQ: IN-1 NUM-1
TEST(CoreFindings, F2b_ScanFinerThanFloatResolutionIsRefused) { expect_refused(kF2b, Status::scan_overflow); }

// The same vehicles at a unit coarse enough for 2^20 units: NUM-1 and NUM-2 hold.
// REQ: NUM-1
TEST(CoreFindings, F2_SameVehiclesAtACoarserUnitHoldNum1) {
  for (const char* json : {kF2a, kF2b}) {
    Input in = Input::from_json(json);
    in.scanner.unit = 1e-4f;
    const Comparison c = compare(in.config(), in.velocity);
    ASSERT_TRUE(c.compared) << in.name << ": " << status_name(c.status_f32);
    EXPECT_TRUE(c.num1_holds) << in.name << ": worst " << c.worst_name << " = " << c.worst_error << " of the bound";
    EXPECT_TRUE(c.num2_holds) << in.name;
  }
}

// F3 (NUM-1, q; closed by refusing heading ranges beyond one turn): q's bound is absolute, 0.1 % of the largest |W| coordinate, but q itself
// can be far larger than W (q_A = h^2/6 max|s| grows with the square of the alpha range while W
// stays near the footprint when the vehicle spins). Here h = 96 rad: q = 46 km, W within 1.35 m;
// float's q is 5 ulp (6.2e-7 relative, 0.029 m) off, 21 times the bound of 1.35 mm. Any float
// q beyond ~1.7e4 max|W| is beyond the bound by its rounding alone.
constexpr const char* kF3 = R"({"name": "F3 NUM-1 q of a wide turn box", "config": {"shape": [[0.45, 0.3], [-0.25, 0.3], [-0.25, -0.3], [0.45, -0.3]], "braking": [[1.25, 0.30], [2.5, 1.05], [10, 20]], "latency": 4, "arc_segments": 64, "scanner": {"pose": [0.4, 0.0, 0.0], "fov": [-2.35619449, 2.35619449], "sectors": 540, "unit": 0.001}}, "v": [-5, 5], "w": [-16, 16]})";

// Fixed by a domain rule: a heading range beyond one turn (kMaxAngleRange) is refused.
// REQ: IN-1 NUM-1
TEST(CoreFindings, F3_HeadingRangeBeyondOneTurnIsRefused) {
  expect_refused(kF3, Status::braking_angle_range_too_wide);
}

}  // namespace
}  // namespace sams::reference
