// The stirred tank's liquid (scenes/stirred_tank.hpp): walls, the pitched-blade impeller held by
// direct forcing and the Smagorinsky model together, at the paper's Re = 1440 and tip speed 0.1.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "scene_helpers.hpp"
#include "io/h5archive.hpp"
#include "scenes/stirred_tank.hpp"
#include "scenes/tank_scene.hpp"

using namespace slurry;

namespace {
// Mean u_z / v_tip over the liquid cells with centre radius in [r0, r1) and height in [z0, z1)
// above the bottom (cells).
double mean_uz(const StirredTankLiquid& t, double r0, double r1, double z0, double z1, double tip) {
  const auto& g = t.lattice().grid();
  const double c = 1.0 + 0.5 * t.geometry().W;
  double s = 0;
  int n = 0;
  for (int z = 1; z < g.nz; ++z)
    for (int y = 1; y < g.ny; ++y)
      for (int x = 1; x < g.nx; ++x) {
        const double r = std::hypot(x + 0.5 - c, y + 0.5 - c), h = z + 0.5 - 1.0;
        if (r < r0 || r >= r1 || h < z0 || h >= z1) continue;
        s += t.lattice().uz()[g.index(x, y, z)], ++n;
      }
  return s / n / tip;
}
}  // namespace

// Three revolutions of the CI-sized tank (W = 32, D = 12.8 cells): the liquid's mass stays what it
// was to round-off (walls and the forcing add none), the blades draw liquid down into the impeller
// from above (a sign error in the pitch or the rotation turns it round), and the flow stays below a
// third of the speed of sound. The tank is unbaffled and the liquid swirls with the impeller (u_theta
// ~0.4-0.7 v_tip in the swept disk after a revolution), so below the impeller the liquid comes up
// into it (a rotating disk's suction) and the discharge is radial: measured mean u_z / v_tip -0.07
// to -0.14 above, +0.07 below at 0.5-6 revolutions. The bound, -0.03, is a third of the smallest.
TEST(TankLiquid, DrawsLiquidDownFromAboveAndConservesMass) {
  TankGeometry g;
  g.W = 32;
  const double tip = 0.1;
  StirredTankLiquid t(g, 1440.0, tip, 0.1);
  t.step();
  const double m0 = t.liquid_mass();
  while (t.revolutions() < 3.0) t.step();
  const double D = g.D(), C = g.clearance_over_W * g.W;
  const double above = mean_uz(t, 0.0, 0.5 * D, C + 0.1 * D, C + 0.35 * D, tip);
  const double below = mean_uz(t, 0.0, 0.5 * D, C - 0.35 * D, C - 0.15 * D, tip);
  std::printf("[tank] W = %d, 3 revolutions: mean u_z / v_tip in the swept cylinder above the impeller %.3f, below %.3f; "
              "Np (last step) %.3f; mass change %.1e (dimensionless)\n", g.W, above, below, t.power_number(), t.liquid_mass() / m0 - 1);
  EXPECT_LT(above, -0.03);
  EXPECT_NEAR(t.liquid_mass() / m0, 1.0, 1e-12);
  // the series' momentum diagnostic: the 4-blade impeller on the axis of the square tank pushes the liquid
  // no way sideways (measured 1e-7 rho v_tip W^3 over 0.5-3 revolutions; an impeller off the axis or
  // a blade missing gives ~1e-3); along the axis 3.8e-3 (docs/tank.md)
  double mom[3];
  t.momentum(nullptr, mom);
  const double unit = tip * g.W * g.W * g.W;
  std::printf("[tank] momentum / (rho v_tip W^3): %.2e %.2e %.2e\n", mom[0] / unit, mom[1] / unit, mom[2] / unit);
  EXPECT_LT(std::abs(mom[0] / unit), 1e-5);
  EXPECT_LT(std::abs(mom[1] / unit), 1e-5);
  EXPECT_LT(t.max_speed(), 0.577 / 3.0);
}

// The extremes of the scene's parameters run or are refused up front (docs/tank.md "Stability",
// measured at W = 32 over 4 revolutions): with the model (C = 0.1) the largest tip speed allowed
// (0.15) at Re 20000 runs and keeps max |u| under the speed guard 0.25; without it the lattice
// Reynolds number pi Re / D may reach 50 (a run at 0.95 of it is stable here), above is refused, as
// are a tip speed over 0.15, Re <= 0 and a tank under 16 cells.
TEST(TankLiquid, ExtremesRunOrAreRefused) {
  TankGeometry g;
  g.W = 24;
  for (auto [re, tip, C] : {std::tuple{20000.0, 0.15, 0.1}, std::tuple{0.95 * 50.0 * g.D() / M_PI, 0.1, 0.0}}) {
    StirredTankLiquid t(g, re, tip, C);
    double peak = 0;
    while (t.revolutions() < 2.0) {
      t.step();
      if (t.steps() % 25 == 0) peak = std::max(peak, t.max_speed());
    }
    std::printf("[tank] W = %d, Re %.0f, tip speed %.2f, C %.2f: 2 revolutions, max |u| %.3f (lattice units)\n", g.W, re, tip, C, peak);
    EXPECT_TRUE(std::isfinite(peak));
    EXPECT_LT(peak, 0.25);
  }
  EXPECT_THROW(StirredTankLiquid(g, 1.05 * 50.0 * g.D() / M_PI, 0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(StirredTankLiquid(g, 1440, 0.16, 0.1), std::invalid_argument);
  EXPECT_THROW(StirredTankLiquid(g, -1440, 0.1, 0.1), std::invalid_argument);
  g.W = 8;
  EXPECT_THROW(StirredTankLiquid(g, 1440, 0.1, 0.1), std::invalid_argument);
}

// Restart: 151 steps, a save and a load into a fresh tank, 149 more give the bytes of 300 steps
// straight (the impeller's angle follows from the step, the walls' bounced values travel in the
// canonical populations), saved after an odd step (the AA array's other parity).
TEST(TankLiquid, ResumeIsBitIdentical) {
  TankGeometry g;
  g.W = 24;
  StirredTankLiquid straight(g, 1440.0, 0.1, 0.1), first(g, 1440.0, 0.1, 0.1), second(g, 1440.0, 0.1, 0.1);
  for (int t = 0; t < 300; ++t) straight.step();
  for (int t = 0; t < 151; ++t) first.step();
  const std::string path = ::testing::TempDir() + "tank_restart.h5";
  {
    io::H5Writer w(path, "slurry-test-tank", 1);
    first.save(w);
    w.commit();
  }
  second.load(io::H5Reader(path, "slurry-test-tank", 1));
  EXPECT_EQ(second.steps(), 151);
  for (int t = 0; t < 149; ++t) second.step();
  EXPECT_EQ(straight.lattice().populations(), second.lattice().populations());
  TankGeometry other = g;
  other.W = 28;
  StirredTankLiquid wrong(other, 1440.0, 0.1, 0.1);
  EXPECT_THROW(wrong.load(io::H5Reader(path, "slurry-test-tank", 1)), io::CorruptFile);
}

// The liquid alone clears only the cells the impeller forced last step and computes the bare
// velocity only where its markers read it: the same bytes as clearing and computing everywhere,
// which the path with particles does (given zero coupling forces, its step is the liquid's). The
// drive torque is compared every step, the populations at the end; a tank alternating the two paths
// checks the hand-over both ways (a full clear after a step with particles).
TEST(TankLiquid, ImpellerCellsOnlyGiveTheSameBytes) {
  TankGeometry g;
  g.W = 20;
  StirredTankLiquid everywhere(g, 1440.0, 0.1, 0.1), cells_only(g, 1440.0, 0.1, 0.1), alternating(g, 1440.0, 0.1, 0.1);
  const auto n = everywhere.lattice().grid().n();
  const std::vector<double> zero(n, 0.0);
  LatticeSources none;  // the coupling's sources with no particle in the tank
  none.force_x = zero.data(), none.force_y = zero.data(), none.force_z = zero.data();
  for (int t = 0; t < 40; ++t) {
    everywhere.step(&none, t % 7 == 0);
    cells_only.step(nullptr, t % 7 == 0);
    alternating.step(t % 3 == 0 ? &none : nullptr, t % 7 == 0);
    ASSERT_EQ(everywhere.power_number(), cells_only.power_number()) << "step " << t;
    ASSERT_EQ(everywhere.power_number(), alternating.power_number()) << "step " << t;
  }
  EXPECT_NE(everywhere.power_number(), 0.0);  // the impeller did work: the comparison is not of zeros
  EXPECT_EQ(everywhere.lattice().populations(), cells_only.lattice().populations());
  EXPECT_EQ(everywhere.lattice().populations(), alternating.lattice().populations());
}

// The scene through the solver (`scene: stirred_tank`): slurry info prints the tank's cells and
// steps per revolution, a run writes the tank's series, and a run stopped at half a revolution and
// resumed to one gives the series of the straight run byte for byte; a spec past the measured
// stability limit is refused up front (exit 2, naming the key), and so is a snapshot interval.
TEST(TankLiquid, RunsAndResumesThroughTheSolver) {
  const std::string dir = ::testing::TempDir() + "tank_cli/";
  const std::string bin = SLURRY_BIN;
  ASSERT_EQ(std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str()), 0);
  {
    std::ofstream o(dir + "tank.yaml");
    o << "scene: stirred_tank\ntank: {side_cells: 20}\nrun: {duration: 1.0, sample_every: 0.1, restart_every: 0.25, threads: 1}\n";
  }
  ASSERT_EQ(std::system((bin + " info " + dir + "tank.yaml > " + dir + "info.json").c_str()), 0);
  const std::string info = test::file_text(dir + "info.json");
  EXPECT_NE(info.find("\"scene\": \"stirred_tank\""), std::string::npos) << info;
  EXPECT_NE(info.find("\"steps_per_revolution\""), std::string::npos) << info;
  ASSERT_EQ(std::system((bin + " run " + dir + "tank.yaml --out " + dir + "straight 2> /dev/null").c_str()), 0);
  ASSERT_EQ(std::system((bin + " run " + dir + "tank.yaml --set run.duration=0.5 --out " + dir + "split 2> /dev/null").c_str()), 0);
  ASSERT_EQ(std::system((bin + " resume " + dir + "split --set run.duration=1.0 2> /dev/null").c_str()), 0);
  const std::string a = test::file_text(dir + "straight/series.csv"), b = test::file_text(dir + "split/series.csv");
  EXPECT_EQ(a.substr(0, a.find('\n')), TankScene::kSeriesHeader);
  EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 10);
  EXPECT_EQ(a, b);
  // a run whose series has other columns (written by another solver version) is not resumed into a
  // mixed file: exit 4 (I/O), the file untouched
  {
    const std::string path = dir + "split/series.csv", old_header = "revolutions,step,power_number";
    const std::string rows = b.substr(b.find('\n'));
    std::ofstream(path, std::ios::trunc) << old_header << rows;
  }
  const std::string before = test::file_text(dir + "split/series.csv");
  const int rm = std::system((bin + " resume " + dir + "split --set run.duration=1.5 2> " + dir + "err_cols.txt").c_str());
  EXPECT_EQ(WEXITSTATUS(rm), 4);
  EXPECT_NE(test::file_text(dir + "err_cols.txt").find("its columns are"), std::string::npos) << test::file_text(dir + "err_cols.txt");
  EXPECT_EQ(test::file_text(dir + "split/series.csv"), before);
  const int rc = std::system((bin + " info " + dir + "tank.yaml --set tank.smagorinsky=0 2> " + dir + "err.txt").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_NE(test::file_text(dir + "err.txt").find("Smagorinsky"), std::string::npos);
  // snapshots of the tank are not written yet: asked for, they are refused rather than skipped
  const int rs = std::system((bin + " info " + dir + "tank.yaml --set run.snapshot_every=0.5 2> " + dir + "err2.txt").c_str());
  EXPECT_EQ(WEXITSTATUS(rs), 2);
  EXPECT_NE(test::file_text(dir + "err2.txt").find("run.snapshot_every"), std::string::npos);
}
