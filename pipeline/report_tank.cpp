#include "report_tank.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "report_plot.hpp"
#include "series.hpp"
#include "util.hpp"
#include "views.hpp"

namespace fs = std::filesystem;

namespace slurry::pipe {

namespace {
// The row of the series nearest to `rev` revolutions (NaN past its end).
double at_revolution(const Series& s, const char* col, double rev) {
  const auto *t = s.col("revolutions"), *c = s.col(col);
  if (!t || !c || t->empty()) return NAN;
  const double spacing = t->size() > 1 ? (*t)[1] - (*t)[0] : 0.0;  // a run's last row may fall short of its end
  if (rev > t->back() + spacing) return NAN;
  std::size_t best = 0;
  for (std::size_t i = 0; i < t->size(); ++i)
    if (std::abs((*t)[i] - rev) < std::abs((*t)[best] - rev)) best = i;
  return (*c)[best];
}

// Fig. 8 of one run: a panel per snapshot, the particles with |y - W/2| < 5 d in the x-z plane over
// the liquid speed / v_tip of the mid-plane y = W/2 (positions in units of d).
bool slices(const RunView& r, const fs::path& dir, std::string& caption) {
  const auto rs = run_snapshots(r.row.dir);
  if (!rs) return false;
  const std::vector<fs::path>& snaps = rs->files;
  const long nx = rs->nx, ny = rs->ny, nz = rs->nz;
  const double d = rs->derived["d_lattice"].as<double>(1.0), steps_per_rev = rs->derived["steps_per_revolution"].as<double>(1.0);
  // the axis is at y = 1 + W/2 = (ny + 1)/2 cells, between cells j and j + 1 when W is even: the
  // liquid speed is their mean there (the cell itself when W is odd), the particle band centred on it
  const long j = (ny - 1) / 2, j2 = ny % 2 == 1 ? j + 1 : j;
  const double yc = 0.5 * (ny + 1) / d;  // positions in units of d
  std::string plot = fmt::format("set multiplot layout 1,{}\nset size ratio -1\nset cbrange [0:1]\nset palette rgbformulae 33,13,10\n"
                                 "set xlabel 'x / d'\nset ylabel 'z / d'\nunset key\n", snaps.size());
  const fs::path tmp = dir / "h5dump.tmp";
  std::size_t shown = 0;
  for (std::size_t s = 0; s < snaps.size(); ++s) {
    auto ux = h5_dataset(snaps[s], "/ux", tmp), uy = h5_dataset(snaps[s], "/uy", tmp), uz = h5_dataset(snaps[s], "/uz", tmp);
    auto px = h5_dataset(snaps[s], "/particles/x", tmp), py = h5_dataset(snaps[s], "/particles/y", tmp),
         pz = h5_dataset(snaps[s], "/particles/z", tmp);
    if (ux.size() != std::size_t(nx * ny * nz) || uy.size() != ux.size() || uz.size() != ux.size()) return false;
    const std::string liquid = fmt::format("slice_{}_{}_liquid.dat", r.row.id.substr(0, 8), s);
    const std::string parts = fmt::format("slice_{}_{}_particles.dat", r.row.id.substr(0, 8), s);
    {
      std::ofstream f(dir / liquid);
      for (long k = 0; k < nz; ++k) {
        for (long i = 0; i < nx; ++i) {
          const std::size_t c = std::size_t((k * ny + j) * nx + i), c2 = std::size_t((k * ny + j2) * nx + i);
          auto speed = [&](std::size_t q) { return std::sqrt(ux[q] * ux[q] + uy[q] * uy[q] + uz[q] * uz[q]); };
          f << fmt::format("{} {} {}\n", (i + 0.5) / d, (k + 0.5) / d, 0.5 * (speed(c) + speed(c2)));
        }
        f << "\n";
      }
    }
    {
      std::ofstream f(dir / parts);
      for (std::size_t p = 0; p < px.size() && p < py.size() && p < pz.size(); ++p)
        if (std::abs(py[p] - yc) < 5.0) f << fmt::format("{} {}\n", px[p], pz[p]);
    }
    const long step = std::stol(snaps[s].stem().string().substr(5));
    plot += fmt::format("set title '{:.3g} revolution(s)'\nplot '{}' u 1:2:3 w image, '{}' u 1:2 w p pt 7 ps 0.25 lc rgb 'black'\n",
                        double(step) / steps_per_rev, liquid, parts);
    ++shown;
  }
  plot += "unset multiplot\n";
  const std::string name = "tank_slices_" + r.row.id;
  if (!gnuplot(dir, name, plot, fmt::format("{},{}", 380 * shown + 80, 420))) return false;
  caption = fmt::format("![Fig. 8 slices of run {0}]({1}.png)\n\nRun `{0}`: the vertical mid-plane y = W/2 at each snapshot: the "
                        "liquid speed / v_tip on the axis' plane (colour, 0-1) and, as dots, the particle centres within 5 d of the plane (a slice "
                        "10 d thick, as the paper's Fig. 8). Data: `slice_{2}_*.dat`.\n",
                        r.row.id, name, r.row.id.substr(0, 8));
  return true;
}
}  // namespace

std::string tank_report(const std::vector<RunView>& v, const fs::path& dir) {
  std::vector<const RunView*> tanks;
  for (auto& r : v)
    if (is_tank_run(r)) tanks.push_back(&r);
  if (tanks.empty()) return "";
  std::string md = "## Stirred tank\n\n| run | state | W / Delta | Re | particles | revolutions | Np | suspended at 1 / 4 / 16 / 40 rev | "
                   "cloud height / H at the end | wall s per revolution | core-s per revolution |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::string figures;
  for (const RunView* r : tanks) {
    const Series s = read_series((fs::path(r->row.dir) / "series.csv").string());
    const auto* t = s.col("revolutions");
    const double revs = t && !t->empty() ? t->back() : 0.0;
    const StatRow* np = r->stat("power_number");
    std::string susp;
    for (double rev : {1.0, 4.0, 16.0, 40.0}) {
      const double x = at_revolution(s, "suspended_fraction", rev);
      susp += (susp.empty() ? "" : " / ") + (std::isnan(x) ? std::string("-") : fmt::format("{:.3f}", x));
    }
    const auto* cloud = s.col("cloud_height");
    const double per_rev_wall = r->cost && revs > 0 ? r->cost->wall_s / revs : NAN;
    const double per_rev_core = r->cost && revs > 0 ? r->cost->core_seconds / revs : NAN;
    md += fmt::format("| `{}` | {} | {} | {} | {} | {:.2f} | {} | {} | {} | {} | {} |\n", r->row.id.substr(0, 8), r->row.state,
                      r->value("tank.side_cells"), r->value("tank.reynolds"),
                      std::stod(r->value("tank.solids_fraction")) > 0 ? "yes" : "none", revs,
                      np ? value_pm(np->mean, np->err) + fmt::format(" (from {:.2g} rev)", np->window_start) : "-",
                      s.col("suspended_fraction") ? susp : "-",
                      cloud && !cloud->empty() ? fmt::format("{:.3f}", cloud->back()) : "-", fmt_num(per_rev_wall, 3),
                      fmt_num(per_rev_core, 3));
    if (t && s.col("power_number")) {
      const std::string dat = fmt::format("tank_{}.dat", r->row.id);
      {
        std::ofstream f(dir / dat);
        f << "# revolutions power_number suspended_fraction cloud_height mean_height\n";
        auto col = [&](const char* c, std::size_t i) { return s.col(c) ? s.data.at(c)[i] : NAN; };
        for (std::size_t i = 0; i < s.rows(); ++i)
          f << fmt::format("{} {} {} {} {}\n", (*t)[i], col("power_number", i), col("suspended_fraction", i),
                           col("cloud_height", i), col("mean_height", i));
      }
      const std::string name = "tank_series_" + r->row.id;
      const std::string body = fmt::format(
          "set title 'run {}'\nset xlabel 'revolutions'\nset ylabel 'power number Np'\nset y2label 'fraction (dimensionless)'\n"
          "set y2range [0:1]\nset ytics nomirror\nset y2tics\nset key outside right\nset yrange [0:*]\n"
          "plot '{}' u 1:2 w l t 'Np', '' u 1:3 axes x1y2 w l lw 2 t 'suspended fraction', '' u 1:4 axes x1y2 w l dt 2 "
          "t 'cloud height / H', '' u 1:5 axes x1y2 w l dt 3 t 'mean height / H'\n",
          r->row.id.substr(0, 8), dat);
      if (gnuplot(dir, name, body, "900,420"))
        figures += fmt::format("\n![run {0}]({1}.png)\n\nRun `{0}`: the power number 2 pi T / (rho n^2 D^5) (left) and the "
                               "bed's observables (right, dimensionless) against revolutions. Data: `{2}`.\n",
                               r->row.id, name, dat);
    }
    std::string cap;
    if (slices(*r, dir, cap)) figures += "\n" + cap;
  }
  md += "\n`Np`: mean ± one standard error over the quasi-steady window of the power number (the manager's statistics); "
        "`suspended`: the fraction of particles whose centre lies more than d/2 above the initial bed's top (docs/tank.md), "
        "at the series row nearest each revolution ('-': not reached); cost from the run's own records.\n";
  return md + figures;
}

}  // namespace slurry::pipe
