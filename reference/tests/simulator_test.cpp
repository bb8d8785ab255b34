#include <gtest/gtest.h>
#include <cstdio>
#include <cmath>
#include "reference/simulator.hpp"
using namespace sams::sim;
SimVehicle demo(BrakeKind k, std::vector<std::array<double,3>> layout, double total) {
  SimVehicle v; v.shape = {{0.45f,0.3f},{-0.25f,0.3f},{-0.25f,-0.3f},{0.45f,-0.3f}}; v.mass=80; v.v_max=2.5;
  double wsum=0; for (auto& l: layout) wsum += l[2];
  for (auto& l: layout) v.brakes.push_back({l[0], l[1], k, total*l[2]/wsum}); return v;
}
TEST(Scratch, Grid) {
  std::vector<std::pair<const char*, std::vector<std::array<double,3>>>> layouts = {
    {"symmetric", {{0,0.25,1},{0,-0.25,1}}},
    {"asym3to1", {{0,0.25,3},{0,-0.25,1}}},
    {"frontback", {{0.3,0,1},{-0.2,0,1}}},
    {"corners", {{0.4,0.25,1},{0.4,-0.25,1},{-0.2,0.25,1},{-0.2,-0.25,1}}},
    {"frontaxle", {{0.35,0.25,1},{0.35,-0.25,1}}},
    {"wide", {{0,0.3,1},{0,-0.3,1}}},
  };
  for (auto [k,c] : {std::pair{BrakeKind::coulomb,240.0}, {BrakeKind::proportional,200.0}, {BrakeKind::power,400.0}}) {
    for (auto& [name, lay] : layouts) {
      auto v = demo(k, lay, c);
      for (int m : {1,2,9}) {
      auto t = measure_table(v, equally_spaced_speeds(v, m));
      double worst=0; double wv=0, ww=0; int viol=0, n=0;
      for (int i=0;i<=50;++i) for (int j=-60;j<=60;++j) {
        double vv = 2.5*i/50*1.5, w = 0.1*j;
        if (std::hypot(vv, 0.541*w) > 3.74) continue;
        auto b = check_bm3(v, t.core, (float)vv, (float)w);
        if (b.core_status != sams::Status::safe) continue;
        ++n; if (!b.holds) ++viol;
        if (b.worst_ratio() > worst) { worst=b.worst_ratio(); wv=vv; ww=w; }
      }
      printf("%-12s %-10s m=%d n=%d viol=%d worst=%.5f at v=%.3f w=%.2f\n", brake_kind_name(k), name, m, n, viol, worst, wv, ww);
      }
    }
  }
}
