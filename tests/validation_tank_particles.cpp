// Particles in the stirred tank (scenes/tank_particles.hpp): the impeller's contact surface lies on
// its markers, the suspension's step resumes to the byte and keeps every particle in the liquid, and
// the solver runs, resumes and refuses it as it does the liquid alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include <omp.h>
#include <string>
#include <vector>

#include "io/h5archive.hpp"
#include "particles/impeller_contact.hpp"
#include "scene_helpers.hpp"
#include "scenes/stirred_tank.hpp"
#include "scenes/tank_particles.hpp"
#include "scenes/tank_scene.hpp"

using namespace slurry;

namespace {
TankGeometry small_tank() {
  TankGeometry g;
  g.W = 32;
  return g;
}
// the CI-sized suspension: d = 0.998 cells at D = 12.8, Re scaled to the paper's Archimedes number
TankSuspensionParameters small_suspension() {
  TankSuspensionParameters s;
  s.d_over_D = 0.078;
  return s;
}
constexpr double kSmallRe = 422.0;
}  // namespace

// The blade's contact plane is the plate of its markers: a sphere whose centre sits at an interior
// marker plus (d/2 + t/2 - e) along the plate's normal, the normal taken from the markers themselves
// (the cross product of neighbours along the span and the chord), feels k e along that normal, at
// any impeller angle (rotated as the markers are); past the blade tip by more than d/2 + t/2 it
// feels nothing; at the shaft it is pushed radially by k e (each contact names its part, as the
// overlap warning does: the blade's index, or `blades` for the hub and shaft). The torque the contact reports is the
// force's about the axis, positive where the blade pushes the particle along the rotation.
TEST(TankParticles, ImpellerContactSitsOnTheMarkers) {
  const TankGeometry g = small_tank();
  const double D = g.D(), rs = g.shaft_radius_over_D * D, h = g.blade_height_over_D * D, k = 2.0, d = 1.0, e = 0.01;
  const SurfaceMarkers m = pitched_blade_impeller(g);
  const int nr = int(std::lround(0.5 * D - rs)), ns = int(std::lround(h));
  const double zb = -0.5 * h * std::cos(g.pitch_deg * M_PI / 180.0);  // the hub's bottom: the blades' lowest point
  ImpellerContact c{.centre = {20.0, 21.0, 11.0}, .blades = g.blades, .pitch = g.pitch_deg * M_PI / 180.0,
                    .hub_radius = rs, .tip_radius = 0.5 * D, .chord = h, .half_thickness = 0.35, .shaft_radius = rs,
                    .shaft_top = 8.0, .stiffness = k, .hub_bottom = zb};
  for (double angle : {0.0, 0.7, 2.5}) {
    const double ca = std::cos(angle), sa = std::sin(angle);
    auto world = [&](int i, double out[3]) {
      out[0] = ca * m.x[i] - sa * m.y[i], out[1] = sa * m.x[i] + ca * m.y[i], out[2] = m.z[i];
    };
    for (int blade = 0; blade < g.blades; ++blade) {
      const int i = blade * nr * ns + (nr / 2) * ns + ns / 2;  // an interior marker: (span, chord) = (nr/2, ns/2)
      double p0[3], pr[3], ps[3];
      world(i, p0), world(i + ns, pr), world(i + 1, ps);
      const double a[3] = {pr[0] - p0[0], pr[1] - p0[1], pr[2] - p0[2]}, b[3] = {ps[0] - p0[0], ps[1] - p0[1], ps[2] - p0[2]};
      double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (double& v : n) v /= len;
      for (int side : {+1, -1}) {
        Particles p;
        p.diameter = d;
        p.resize(1, false);
        const double off = side * (0.5 * d + 0.35 - e);
        p.x[0] = c.centre[0] + p0[0] + off * n[0], p.y[0] = c.centre[1] + p0[1] + off * n[1];
        p.z[0] = c.centre[2] + p0[2] + off * n[2];
        double torque = 0;
        const double overlap = c(p, angle, &torque);
        EXPECT_NEAR(overlap, e / d, 1e-12);
        std::vector<int> parts;  // the part the overlap warning names: this blade alone
        c.for_each_contact(p, angle, [&](std::size_t, double, const double*, int part) { parts.push_back(part); });
        EXPECT_EQ(parts, std::vector<int>{blade});
        // the torque about the axis on the particle: (r x F)_z, positive on the face that leads the rotation
        const double rx = p.x[0] - c.centre[0], ry = p.y[0] - c.centre[1];
        EXPECT_NEAR(torque, rx * p.fy[0] - ry * p.fx[0], 1e-12);
        EXPECT_GT(torque * side * (rx * n[1] - ry * n[0]), 0.0);
        EXPECT_NEAR(p.fx[0], side * k * e * n[0], 1e-12);
        EXPECT_NEAR(p.fy[0], side * k * e * n[1], 1e-12);
        EXPECT_NEAR(p.fz[0], side * k * e * n[2], 1e-12);
      }
    }
  }
  Particles p;
  p.diameter = d;
  p.resize(4, false);
  p.x[0] = c.centre[0] + 0.5 * D + 0.5 * d + 0.36, p.y[0] = c.centre[1], p.z[0] = c.centre[2];  // clear of the tip
  p.x[1] = c.centre[0], p.y[1] = c.centre[1] + rs + 0.5 * d - e, p.z[1] = c.centre[2] + 5.0;   // on the shaft
  p.x[2] = c.centre[0] + 0.3, p.y[2] = c.centre[1], p.z[2] = c.centre[2] + zb - 0.5 * d + e;  // under the hub
  p.x[3] = c.centre[0] + 0.3, p.y[3] = c.centre[1], p.z[3] = c.centre[2] + 3.0;  // inside the shaft, above the blades' reach
  c(p, 0.0);
  std::vector<int> shaft_parts;  // the shaft, the hub's face and the inside are the part `blades`
  c.for_each_contact(p, 0.0, [&](std::size_t i, double, const double*, int part) { if (i > 0) shaft_parts.push_back(part); });
  EXPECT_EQ(shaft_parts, std::vector<int>(3, g.blades));
  EXPECT_EQ(p.fx[0], 0.0);
  EXPECT_EQ(p.fy[0], 0.0);
  EXPECT_EQ(p.fz[0], 0.0);
  EXPECT_NEAR(p.fy[1], k * e, 1e-12);
  EXPECT_NEAR(p.fx[1], 0.0, 1e-12);
  EXPECT_EQ(p.fz[1], 0.0);
  // the hub is closed below (a particle reaching it from under the impeller is pushed down, by no
  // more than its overlap: the open hub let particles in, then threw them out by k (d/2 + r_s))
  EXPECT_NEAR(p.fz[2], -k * e, 1e-12);
  EXPECT_EQ(p.fx[2], 0.0);
  EXPECT_NEAR(p.fx[3], k * (0.5 * d + rs - 0.3), 1e-12);  // out through the nearer face, the side
  EXPECT_EQ(p.fz[3], 0.0);
}

// The impeller's overlap, d/2 (+ t/2) less the signed distance to the nearest blade, hub or shaft,
// grows continuously from 0 wherever a particle comes in: along lines 0.01 cells apart through the
// whole tank (vertical lines near the axis, lines along x and y across the impeller) no step changes
// it by more than the step (a distance is 1-Lipschitz; 1e-9 for rounding). An open end of the
// cylinder breaks this by up to d/2 + r_s at once: the shaft's top, 2 cells under the lid, let the
// paper's tank's particles in from above (overlaps of 2.0 and 2.3 d over 40 revolutions). The shaft
// reaches the lid: a particle under the lid, 0.3 cells off the axis, is pushed out radially.
TEST(TankParticles, ImpellerOverlapGrowsContinuouslyThroughTheTank) {
  const TankGeometry g = small_tank();
  StirredTankLiquid liquid(g, kSmallRe, 0.1, 0.1);
  const TankParticles tp(liquid, small_suspension());
  const ImpellerContact& c = tp.impeller_contact();
  const double d = tp.units().d, h = 0.01, lid = g.H() + 1.0, reach = c.tip_radius + 0.5 * d + 1.0;
  auto overlaps = [&](Particles& p, double angle) {  // the largest overlap of each particle, cells
    std::vector<double> o(p.size(), 0.0);
    c.for_each_contact(p, angle, [&](std::size_t i, double delta, const double*, int) { o[i] = std::fmax(o[i], delta); });
    return o;
  };
  auto line = [&](const double a[3], const double e[3], double length) {
    Particles p;
    p.diameter = d;
    p.resize(std::size_t(length / h) + 1, false);
    for (std::size_t i = 0; i < p.size(); ++i)
      p.x[i] = a[0] + i * h * e[0], p.y[i] = a[1] + i * h * e[1], p.z[i] = a[2] + i * h * e[2];
    return p;
  };
  int lines = 0, touching = 0;
  auto check = [&](Particles p, double angle) {
    const std::vector<double> o = overlaps(p, angle);
    ++lines, touching += *std::max_element(o.begin(), o.end()) > 0;
    for (std::size_t i = 1; i < o.size(); ++i)
      ASSERT_LE(std::abs(o[i] - o[i - 1]), h * (1 + 1e-9))
          << "at (" << p.x[i] << ", " << p.y[i] << ", " << p.z[i] << "), angle " << angle << ": " << o[i - 1] << " -> " << o[i];
  };
  for (double angle : {0.0, 0.4, 1.3}) {
    for (double r : {0.0, 0.15, 0.3, 0.5, 0.8, 1.1, 2.0, 4.0})
      for (double th : {0.0, 1.0, 2.2}) {
        const double a[3] = {c.centre[0] + r * std::cos(th), c.centre[1] + r * std::sin(th), 1.0}, up[3] = {0, 0, 1};
        check(line(a, up, lid - 1.0), angle);
      }
    for (double dz = -4.0; dz <= 4.0; dz += 0.37)
      for (double off = -reach; off <= reach; off += 0.9) {
        const double ax[3] = {c.centre[0] - reach, c.centre[1] + off, c.centre[2] + dz}, ex[3] = {1, 0, 0};
        const double ay[3] = {c.centre[0] + off, c.centre[1] - reach, c.centre[2] + dz}, ey[3] = {0, 1, 0};
        check(line(ax, ex, 2 * reach), angle), check(line(ay, ey, 2 * reach), angle);
      }
  }
  EXPECT_GT(touching, lines / 4);  // the lines cross the impeller: the check is not vacuous
  Particles p;
  p.diameter = d;
  p.resize(1, false);
  p.x[0] = c.centre[0] + 0.3, p.y[0] = c.centre[1], p.z[0] = lid - 0.5 * d;  // touching the lid, beside the axis
  c(p, 0.0);
  EXPECT_NEAR(p.fx[0], c.stiffness * (0.5 * d + c.shaft_radius - 0.3), 1e-12);
  EXPECT_EQ(p.fz[0], 0.0);
}

// An impact: a particle at rest on a blade's face that the rotating blade moves into leaves with the
// blade's normal speed plus kRestitution of the approach (its relative normal velocity reversed and
// halved); one moving away from the face is left alone; the impulse's torque about the axis is added.
TEST(TankParticles, ImpellerImpactReboundsWithTheRestitution) {
  const TankGeometry g = small_tank();
  const double D = g.D(), rs = g.shaft_radius_over_D * D, h = g.blade_height_over_D * D, d = 1.0;
  ImpellerContact c{.centre = {20.0, 21.0, 11.0}, .blades = g.blades, .pitch = g.pitch_deg * M_PI / 180.0,
                    .hub_radius = rs, .tip_radius = 0.5 * D, .chord = h, .half_thickness = 0.35, .shaft_radius = rs,
                    .shaft_top = 8.0, .stiffness = 2.0, .hub_bottom = -0.5 * h};
  const double omega = 0.01, r = 0.35 * D;  // a point of blade 0 (along +x at angle 0) at mid chord
  for (int side : {+1, -1}) {
    // blade 0's plate normal at angle 0: (0, cos pitch, -sin pitch) in (x, y, z) (the chord runs along
    // (0, sin pitch, cos pitch)); a particle on either face, 0.01 into the contact
    const double cp = std::cos(c.pitch), sp = std::sin(c.pitch), off = side * (0.5 * d + 0.35 - 0.01);
    Particles p;
    p.diameter = d, p.mass = 3.0;
    p.resize(1, false);
    p.x[0] = c.centre[0] + r, p.y[0] = c.centre[1] + off * cp, p.z[0] = c.centre[2] - off * sp;
    const double n[3] = {0.0, side * cp, -side * sp}, vb[3] = {-omega * (p.y[0] - c.centre[1]), omega * r, 0.0};
    const double vn0 = -(vb[0] * n[0] + vb[1] * n[1]);  // at rest: (v - v_b) . n
    double torque = 0;
    c.reflect_approach(p, 0.0, omega, &torque);
    const double vn1 = (p.ux[0] - vb[0]) * n[0] + (p.uy[0] - vb[1]) * n[1] + (p.uz[0] - vb[2]) * n[2];
    if (vn0 < 0) {  // the leading face: the blade moves into it
      EXPECT_NEAR(vn1, -ImpellerContact::kRestitution * vn0, 1e-15);
      const double rx = p.x[0] - c.centre[0], ry = p.y[0] - c.centre[1];
      EXPECT_NEAR(torque, p.mass * (rx * p.uy[0] - ry * p.ux[0]), 1e-15);
      EXPECT_GT(torque, 0.0);
    } else {  // the trailing face moves away from it: untouched
      EXPECT_EQ(p.ux[0], 0.0);
      EXPECT_EQ(p.uy[0], 0.0);
      EXPECT_EQ(p.uz[0], 0.0);
      EXPECT_EQ(torque, 0.0);
    }
  }
}

// The suspension's step: 61 steps, a save, a load into a fresh tank and 59 more give the bytes of
// 120 steps straight (particles in their stored order and the populations), saved after an odd step.
// Every centre stays inside the liquid, at most the contact limit (1% d) into a wall's range, and
// the liquid mass sum phi_c rho is held by the mass remedy to a few steps' drift: without it the mass
// source's discrete mismatch (issue 21) drifts by 6.6e-5 over the 120 steps, with it the residual is
// 1.2e-6 (the deadbeat correction lags one step), below 5% of that.
TEST(TankParticles, SuspensionResumesAndStaysInTheTank) {
  const TankGeometry g = small_tank();
  const test::ThreadGuard restore;
  auto make = [&] {
    auto liquid = std::make_unique<StirredTankLiquid>(g, kSmallRe, 0.1, 0.1);
    auto parts = std::make_unique<TankParticles>(*liquid, small_suspension());
    return std::make_pair(std::move(liquid), std::move(parts));
  };
  auto [l1, p1] = make();
  p1->initialise();
  l1->prepare_step();
  const double m0 = p1->liquid_mass(l1->lattice());
  for (int t = 0; t < 61; ++t) p1->step(*l1, true);
  const std::string path = ::testing::TempDir() + "tank_particles_restart.h5";
  {
    io::H5Writer w(path, "slurry-test-tank", 1);
    l1->save(w), p1->save(w);
    w.commit();
  }
  auto [l2, p2] = make();
  {
    const io::H5Reader r(path, "slurry-test-tank", 1);
    l2->load(r), p2->load(r, *l2);
  }
  omp_set_num_threads(std::max(2, restore.saved));  // the second half on more threads: the same bytes
  for (int t = 0; t < 59; ++t) p1->step(*l1, true), p2->step(*l2, true);
  EXPECT_EQ(l1->lattice().populations(), l2->lattice().populations());
  EXPECT_EQ(p1->particles().x, p2->particles().x);
  EXPECT_EQ(p1->particles().uz, p2->particles().uz);
  const Particles& p = p1->particles();
  const double d = p.diameter, lo = 1.0 + 0.49 * d, hx = g.W + 1.0 - 0.49 * d, hz = g.H() + 1.0 - 0.49 * d;
  for (std::size_t k = 0; k < p.size(); ++k) {
    ASSERT_TRUE(p.x[k] > lo && p.x[k] < hx && p.y[k] > lo && p.y[k] < hx && p.z[k] > lo && p.z[k] < hz)
        << "particle " << k << " at (" << p.x[k] << ", " << p.y[k] << ", " << p.z[k] << ")";
  }
  const double drift = p1->liquid_mass(l1->lattice()) / m0 - 1.0;
  // without the remedy the same 120 steps drift by the mass source's mismatch
  TankSuspensionParameters off = small_suspension();
  off.mass_remedy = false;
  auto l3 = std::make_unique<StirredTankLiquid>(g, kSmallRe, 0.1, 0.1);
  auto p3 = std::make_unique<TankParticles>(*l3, off);
  p3->initialise();
  for (int t = 0; t < 120; ++t) p3->step(*l3, true);
  const double drift_off = p3->liquid_mass(l3->lattice()) / m0 - 1.0;
  std::printf("tank liquid mass over 120 steps: %.3e with the remedy, %.3e without\n", drift, drift_off);
  EXPECT_GT(std::abs(drift_off), 1e-5);
  EXPECT_LT(std::abs(drift), 0.05 * std::abs(drift_off));
}

// The overlap warning's diagnosis: a tank resumed from a file in which one particle sits 0.4 d from
// another (an overlap of 0.6 d, twice the reported 0.3 d) names that pair after a step, by the
// particles' ids, with their positions, and the row's largest overlap is above the reported one.
TEST(TankParticles, DeepestContactNamesThePair) {
  const TankGeometry g = small_tank();
  StirredTankLiquid l1(g, kSmallRe, 0.1, 0.1);
  TankParticles p1(l1, small_suspension());
  p1.initialise();
  const Particles& p = p1.particles();
  const double d = p.diameter;
  std::vector<double> x = p.x, y = p.y, z = p.z;
  const std::size_t a = 0, b = 1;  // b put 0.4 d from a along +x
  x[b] = x[a] + 0.4 * d, y[b] = y[a], z[b] = z[a];
  const std::string path = ::testing::TempDir() + "tank_deepest.h5";
  {
    io::H5Writer w(path, "slurry-test-tank", 1);
    l1.save(w);
    w.put("px", x), w.put("py", y), w.put("pz", z);
    w.put("pux", p.ux), w.put("puy", p.uy), w.put("puz", p.uz);
    w.put_i64("pid", p.id);
    w.put("liquid_fraction_prev", p1.coupling().liquid_fraction_prev());
    w.put("particle_accumulators", {0.0});
    w.commit();
  }
  StirredTankLiquid l2(g, kSmallRe, 0.1, 0.1);
  TankParticles p2(l2, small_suspension());
  {
    const io::H5Reader r(path, "slurry-test-tank", 1);
    l2.load(r), p2.load(r, l2);
  }
  p2.step(l2, true);
  const std::string what = p2.deepest_contact(l2.omega() * double(l2.steps()));
  const std::string ia = "particle " + std::to_string(p.id[a]) + " at", ib = "particle " + std::to_string(p.id[b]) + " at";
  EXPECT_NE(what.find(ia), std::string::npos) << what;
  EXPECT_NE(what.find(ib), std::string::npos) << what;
  EXPECT_NE(what.find(" with particle "), std::string::npos) << what;
  EXPECT_GT(p2.sample().max_overlap_d, TankParticles::kReportedOverlap);
}

// Through the solver: slurry info names the particle count, the modules and the impact overlap, a run writes the
// particle columns and the snapshots of tank.snapshot_revolutions, a run stopped at half a revolution and resumed gives the straight series byte for
// byte, and a particle diameter outside 0.75-2 cells or a list of revolutions that does not increase
// is refused up front naming the key.
TEST(TankParticles, RunsAndResumesThroughTheSolver) {
  const std::string dir = ::testing::TempDir() + "tank_particles_cli/";
  const std::string bin = SLURRY_BIN;
  ASSERT_EQ(std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str()), 0);
  {
    std::ofstream o(dir + "tank.yaml");
    o << "scene: stirred_tank\ntank: {side_cells: 20, reynolds: 330, solids_fraction: 0.1, d_over_D: 0.1}\n"
         "run: {duration: 0.6, sample_every: 0.1, restart_every: 0.3, threads: 1}\n";
  }
  ASSERT_EQ(std::system((bin + " info " + dir + "tank.yaml > " + dir + "info.json").c_str()), 0);
  const std::string info = test::file_text(dir + "info.json");
  EXPECT_NE(info.find("\"impeller_contacts\""), std::string::npos) << info;
  EXPECT_NE(info.find("\"mass_remedy\""), std::string::npos) << info;  // physics.mass_remedy's default
  // two particles closing head-on at the tip speed 0.1, t_c 10 steps, d = 0.1 x 0.4 x 20 = 0.8 cells:
  // 0.1 x 10 / (sqrt 2 pi 0.8)
  EXPECT_NE(info.find("\"impact_overlap_d\": 0.2813"), std::string::npos) << info;
  EXPECT_EQ(info.find("\"particles\": 0,"), std::string::npos) << info;
  ASSERT_EQ(std::system((bin + " run " + dir + "tank.yaml --set 'tank.snapshot_revolutions=[0.2, 0.6]' --out " + dir +
                         "straight 2> /dev/null").c_str()), 0);
  ASSERT_EQ(std::system((bin + " run " + dir + "tank.yaml --set run.duration=0.3 --out " + dir + "split 2> /dev/null").c_str()), 0);
  ASSERT_EQ(std::system((bin + " resume " + dir + "split --set run.duration=0.6 2> /dev/null").c_str()), 0);
  const std::string a = test::file_text(dir + "straight/series.csv"), b = test::file_text(dir + "split/series.csv");
  EXPECT_EQ(a.substr(0, a.find('\n')), std::string(TankScene::kSeriesHeader) + TankScene::kParticleColumns);
  EXPECT_EQ(a, b);
  // the snapshots asked for, after steps round(0.2 x 251) = 50 and 151 (the last), and their index
  EXPECT_TRUE(std::filesystem::exists(dir + "straight/snapshots/snap_00000050.h5"));
  EXPECT_TRUE(std::filesystem::exists(dir + "straight/snapshots/snap_00000151.h5"));
  const std::string xdmf = test::file_text(dir + "straight/snapshots/fields.xdmf");
  EXPECT_NE(xdmf.find("snap_00000151.h5"), std::string::npos);
  EXPECT_NE(xdmf.find("particles"), std::string::npos);
  const int rl = std::system((bin + " info " + dir + "tank.yaml --set 'tank.snapshot_revolutions=[4, 1]' 2> " + dir + "err_list.txt").c_str());
  EXPECT_EQ(WEXITSTATUS(rl), 2);
  EXPECT_NE(test::file_text(dir + "err_list.txt").find("tank.snapshot_revolutions"), std::string::npos);
  const int rc = std::system((bin + " info " + dir + "tank.yaml --set tank.d_over_D=0.05 2> " + dir + "err.txt").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  const std::string err = test::file_text(dir + "err.txt");
  EXPECT_NE(err.find("tank.d_over_D = 0.05"), std::string::npos) << err;
  EXPECT_NE(err.find("[0.75, 2]"), std::string::npos) << err;
  // what the tank's particles cannot do is refused up front too, naming the key
  for (const char* bad : {"numerics.lambda_over_d=inf", "physics.drag.velocity=undisturbed", "physics.rotation=true",
                          "tank.snapshot_revolutions=[0.3, 0.7]"}) {
    const std::string key = std::string(bad).substr(0, std::string(bad).find('='));
    const int r = std::system((bin + " info " + dir + "tank.yaml --set '" + bad + "' 2> " + dir + "err3.txt").c_str());
    EXPECT_EQ(WEXITSTATUS(r), 2) << bad;
    EXPECT_NE(test::file_text(dir + "err3.txt").find(key), std::string::npos) << test::file_text(dir + "err3.txt");
  }
}

// The suspension at the extremes of its parameters (W = 32, 0.5 revolution each; measured): the
// largest tip speed allowed (0.15) with the paper's Shields number, and the smallest Shields number
// allowed (5% above the bed-weight limit: the heaviest particles) at tip speed 0.1, both run with
// every particle inside the tank and the largest overlap under 10% d (measured 6.6% and 5.8%: at the
// large tip speed the blades strike particles, an impact at relative speed v sinks v t_c / pi = 0.48 v
// cells in at t_c = 10 steps; at the small Shields number the bed's bottom layer carries 4.8% d by
// construction; 10% is the bound that still keeps pairs apart by 0.9 d). A Shields number below
// the limit, a particle diameter outside 0.75-2 cells and a bed that reaches the blades are refused
// up front, each naming its key.
TEST(TankParticles, ExtremesRunOrAreRefused) {
  const TankGeometry g = small_tank();
  TankSuspensionParameters base = small_suspension();
  const TankSuspensionUnits u = derive_tank_suspension(g, kSmallRe, 0.1, base);
  const double theta_min = base.shields * u.bed_weight_overlap / base.max_weight_overlap;
  struct Case { double tip, shields; };
  for (const Case c : {Case{0.15, base.shields}, Case{0.1, 1.05 * theta_min}}) {
    StirredTankLiquid liquid(g, kSmallRe, c.tip, 0.1);
    TankSuspensionParameters s = base;
    s.shields = c.shields;
    TankParticles parts(liquid, s);
    parts.initialise();
    double overlap = 0;
    const int steps = int(0.5 * liquid.steps_per_revolution());
    for (int t = 0; t < steps; ++t) {
      parts.step(liquid, t + 1 == steps);
      if (t % 20 == 19) overlap = std::max(overlap, parts.sample().max_overlap_d);
    }
    overlap = std::max(overlap, parts.sample().max_overlap_d);
    EXPECT_LT(liquid.max_speed(), 0.25) << "tip " << c.tip << " shields " << c.shields;
    EXPECT_LT(overlap, 0.10) << "tip " << c.tip << " shields " << c.shields;
    const Particles& p = parts.particles();
    for (std::size_t k = 0; k < p.size(); ++k)
      ASSERT_TRUE(std::isfinite(p.z[k]) && p.z[k] > 1.0 && p.z[k] < g.H() + 1.0) << "tip " << c.tip << " particle " << k;
    std::printf("tip %.2f shields %.3g: max overlap %.3g d\n", c.tip, c.shields, overlap);
  }
  auto refused = [&](TankSuspensionParameters s, const char* key) {
    try {
      derive_tank_suspension(g, kSmallRe, 0.1, s);
      ADD_FAILURE() << "not refused: " << key;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  TankSuspensionParameters s = base;
  s.shields = 0.95 * theta_min;
  refused(s, "tank.shields");
  s = base, s.d_over_D = 0.05;  // d = 0.64 cells
  refused(s, "tank.d_over_D");
  s = base, s.solids_fraction = 0.2;  // the bed's top within d/2 of the blades
  refused(s, "tank.solids_fraction");
}
