#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <yaml-cpp/yaml.h>

#include "calibrate.hpp"
#include "report_plot.hpp"
#include "report_tank.hpp"
#include "series.hpp"
#include "util.hpp"
#include "views.hpp"

namespace fs = std::filesystem;

namespace slurry::pipe {

namespace {

// Cross-section through the middle of the box (z = nz/2) of a run's newest snapshot: liquid
// velocity vectors in the x-y plane and the particles cut by the plane, coloured by speed
// (paper Figs. 1-2; gravity along -x). Returns false if the run has no snapshot.
bool cross_section(const RunView& r, const fs::path& dir, std::string& caption) {
  const auto rs = run_snapshots(r.row.dir);
  if (!rs) return false;
  const fs::path snap = rs->files.back();
  const long nx = rs->nx, ny = rs->ny, nz = rs->nz;
  const double d = rs->derived["d_lattice"].as<double>(1.0);
  fs::path tmp = dir / "h5dump.tmp";
  auto ux = h5_dataset(snap, "/ux", tmp), uy = h5_dataset(snap, "/uy", tmp);
  auto px = h5_dataset(snap, "/particles/x", tmp), py = h5_dataset(snap, "/particles/y", tmp),
       pz = h5_dataset(snap, "/particles/z", tmp), pux = h5_dataset(snap, "/particles/ux", tmp),
       puy = h5_dataset(snap, "/particles/uy", tmp), puz = h5_dataset(snap, "/particles/uz", tmp);
  if (ux.size() != static_cast<std::size_t>(nx * ny * nz) || uy.size() != ux.size()) return false;
  const long k = nz / 2;
  const double zc = k + 0.5;
  double umax = 1e-30;
  for (long j = 0; j < ny; ++j)
    for (long i = 0; i < nx; ++i) {
      std::size_t c = static_cast<std::size_t>((k * ny + j) * nx + i);  // [nz][ny][nx], x fastest
      umax = std::max(umax, std::hypot(ux[c], uy[c]));
    }
  {
    std::ofstream f(dir / "section_liquid.dat");
    const double scale = 0.9 / umax;  // longest arrow: 0.9 cells
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < nx; ++i) {
        std::size_t c = static_cast<std::size_t>((k * ny + j) * nx + i);
        f << fmt::format("{} {} {} {}\n", i + 0.5, j + 0.5, ux[c] * scale, uy[c] * scale);
      }
  }
  std::size_t cut = 0;
  {
    std::ofstream f(dir / "section_particles.dat");
    for (std::size_t p = 0; p < px.size() && p < py.size() && p < pz.size() && p < pux.size(); ++p) {
      double dz = std::remainder(pz[p] - zc, static_cast<double>(nz));
      if (std::abs(dz) >= d / 2) continue;
      double rad = std::sqrt(d * d / 4 - dz * dz);
      double speed = std::sqrt(pux[p] * pux[p] + (p < puy.size() ? puy[p] * puy[p] : 0) + (p < puz.size() ? puz[p] * puz[p] : 0));
      f << fmt::format("{} {} {} {}\n", std::fmod(px[p] + nx, nx), std::fmod(py[p] + ny, ny), rad, speed);
      ++cut;
    }
  }
  std::string body = fmt::format(
      "set size ratio -1\nset xrange [{0}:0]\nset yrange [0:{1}]\nset xlabel 'x / Delta (gravity to the left)'\n"
      "set ylabel 'y / Delta'\nset cblabel 'particle speed / u_inf'\nset palette rgbformulae 33,13,10\n"
      "set title 'run {2}, z = {3} Delta, {4} (arrows: liquid velocity, longest = {5} u_inf)'\n"
      "plot 'section_particles.dat' u 1:2:3:4 w circles fs transparent solid 0.6 lc palette notitle, "
      "'section_liquid.dat' u 1:2:3:4 w vectors head size 0.3,20 lc rgb 'black' notitle\n",
      nx, ny, r.row.id.substr(0, 8), k, snap.stem().string(), fmt_num(umax, 3));
  if (!gnuplot(dir, "cross_section", body, "1100,650")) return false;
  caption = fmt::format("Run `{}` ({}), snapshot `{}`: liquid velocity in the plane z = {} Delta, {} particles cut by the plane, coloured by speed.",
                        r.row.id, r.row.params, snap.filename().string(), k, cut);
  return true;
}

double lam_x(double lam) { return std::isinf(lam) ? 4.0 : lam; }  // uniform mapping plotted at 4

std::string md_escape_cols(const Table& t, const std::vector<std::string>& keep) {
  Table s;
  for (auto& c : keep)
    if (t.col(c) >= 0) s.columns.push_back(c);
  for (auto& r : t.rows) {
    std::vector<std::string> row;
    for (auto& c : s.columns) row.push_back(r[t.col(c)]);
    s.add(row);
  }
  return s.render("md");
}

// Cost against accuracy per setting (cost table rows): x core-seconds per d/u_inf, y the error of
// us in % against the benchmark named in the row (else the finest setting), with error bars of one
// standard error; the dashed line is the benchmark itself. Pareto settings are filled.
bool cost_accuracy_plot(const Table& cost, const fs::path& dir) {
  std::vector<std::string> keys;
  for (auto& c : cost.columns) {
    if (c == "runs") break;
    keys.push_back(c);
  }
  auto at = [&](const std::vector<std::string>& r, const std::string& c) { return r[cost.col(c)]; };
  auto dbl = [](const std::string& x) { return x.empty() ? NAN : std::stod(x); };
  std::ofstream f(dir / "cost_accuracy.dat");
  f << "# core_s_per_d_over_u_inf err_pct err_err_pct pareto label\n";
  int n = 0;
  for (auto& r : cost.rows) {
    double dev = dbl(at(r, "err_vs_benchmark_pct")), us = dbl(at(r, "us")), ue = dbl(at(r, "us_err")), ref = dbl(at(r, "reference"));
    if (std::isnan(dev)) dev = dbl(at(r, "err_vs_finest_pct")), ref = us;
    if (std::isnan(dev) || !(us > 0)) continue;
    std::string label;
    for (auto& k : keys) label += fmt::format("{}{}={}", label.empty() ? "" : ",", k.substr(k.rfind('.') + 1), at(r, k));
    f << fmt::format("{} {} {} {} \"{}\"\n", at(r, "core_s_per_d_over_u_inf"), dev, 100 * ue / ref, at(r, "pareto") == "yes" ? 1 : 0,
                     label.empty() ? "all" : label);
    ++n;
  }
  f.close();  // gnuplot reads it next
  if (n == 0) return false;
  std::string body = fmt::format(
      "set logscale x\nset xlabel 'core-seconds per d/u_inf (CPU time)'\nset ylabel 'error of us / %'\nset key top right\n"
      "set grid\nset offsets graph 0.1, graph 0.3, graph 0.1, graph 0.1\n"
      "plot 0 w l lc rgb 'gray' dt 2 t 'benchmark', "
      "'cost_accuracy.dat' u 1:2:3 w yerrorbars pt 6 lc rgb 'black' t 'setting (± 1 standard error)', "
      "'' u 1:($4 > 0 ? $2 : NaN) w p pt 7 ps 1.5 lc rgb 'red' t 'Pareto front', "
      "'' u 1:2:5 w labels offset 0,1.2 font ',8' notitle\n");
  return gnuplot(dir, "cost_accuracy", body, "900,560");
}

}  // namespace

std::string write_report(const std::string& campaign, const std::vector<RunView>& v, const std::vector<BenchmarkSet>& b,
                         const std::string& out_dir) {
  fs::path dir = fs::absolute(out_dir);
  fs::create_directories(dir);
  auto keys = swept_keys(v);
  std::vector<std::string> pngs;
  std::string md = fmt::format("# Campaign `{}`\n\n{}. Generated {} by `campaign report {}`.\n\n", campaign, state_counts(v),
                               now_iso(), campaign);
  if (!v.empty() && std::all_of(v.begin(), v.end(), is_tank_run)) {  // the tank's own report (report_tank.hpp)
    md += tank_report(v, dir);
    const fs::path path = dir / "report.md";
    write_file_atomic(path.string(), md);
    return path.string();
  }
  // The answer first: each run against its benchmarks, then cost against accuracy.
  Table cmp = compare_table(v, b, "");
  Table cost = cost_table(v, b, "");
  md += "## Against the benchmarks\n\n";
  for (auto& l : split(compare_headline(cmp), '\n'))
    if (!l.empty()) md += "- " + l + "\n";
  md += "\n" + compare_view(cmp, keys).render("md") +
        "\n`value`, `reference`: / u_inf (dimensionless) ± one standard error; `dev_%`: (value - reference) / reference; "
        "`z`: the deviation over the combined error.\n\n";
  md += "## Cost against accuracy\n\n";
  for (auto& l : split(cost_headline(cost), '\n'))
    if (!l.empty()) md += "- " + l + "\n";
  if (cost_accuracy_plot(cost, dir))
    md += "\n![cost against accuracy](cost_accuracy.png)\n\nEach point is a setting (swept keys without `run.seed`); error bars: one "
          "standard error of `us` in % of the reference; red: the Pareto front (no other setting is both cheaper and more "
          "accurate). Reproduce: `campaign report " + campaign + "`; the data is `cost_accuracy.dat`.\n";
  // Per d/Delta, the lambda/d closest to the resolved set (where the campaign sweeps it and one matches).
  if (std::find(keys.begin(), keys.end(), "numerics.lambda_over_d") != keys.end()) {
    try {
      Calibration cal = calibrate(v, b, "", default_weights());
      md += "\n## Calibration of lambda/d\n\n```\n" + calibrate_headline(cal) + "```\n\n" + calibrate_view(cal).render("md") +
            "\n" + calibrate_legend() + "Reproduce: `campaign calibrate " + campaign + "`.\n";
    } catch (const UsageError& e) {
      md += "\n## Calibration of lambda/d\n\nNot computed: " + std::string(e.what()) + ".\n";
    }
  }
  md += "\n# Detail\n\n";
  std::map<std::string, int> counts;
  for (auto& r : v) counts[r.row.state]++;
  md += "| state | runs |\n|---|---|\n";
  for (auto& [s, n] : counts) md += fmt::format("| {} | {} |\n", s, n);
  md += "\nVelocities are divided by u_inf; `us` is the superficial slip (1 - phi)|<u_x> - <u_px>|, `us_seen` the slip "
        "seen by the drag (PHYSICS.md Sec. 8). Errors are one standard error from the integrated autocorrelation time "
        "(Sokal window) over the quasi-steady window (MSER-5 / max effective samples); `n_eff` is the number of "
        "effective samples of `us` in that window.\n\n";

  // Time series with the detected window.
  int nts = 0;
  for (auto& r : v) {
    if (nts >= 16) break;
    Series s = read_series((fs::path(r.row.dir) / "series.csv").string());
    auto* us = r.stat("us");
    if (s.rows() == 0 || !us || !s.col("us")) continue;
    fs::path dat = dir / fmt::format("ts_{}.dat", r.row.id);
    {
      std::ofstream f(dat);
      f << "# t us us_seen ux upx\n";
      for (std::size_t i = 0; i < s.rows(); ++i)
        f << fmt::format("{} {} {} {} {}\n", s.data["t"][i], s.data["us"][i], s.col("us_seen") ? s.data["us_seen"][i] : NAN,
                         s.col("ux") ? s.data["ux"][i] : NAN, s.col("upx") ? s.data["upx"][i] : NAN);
    }
    std::string title;
    for (auto& k : keys) title += fmt::format("{}={} ", k.substr(k.rfind('.') + 1), r.spec.at(k));
    // The resolved us (this project's set, else the paper's), with its error as a band, where it applies.
    std::string ref_band;
    if (auto ref = preferred_resolved_reference(b, r.spec, "us"))
      ref_band = fmt::format("'+' u 1:({}):({}) w filledcurves fs transparent solid 0.2 noborder lc rgb 'gray' "
                             "t '{} {} ± {}', ", ref->value - ref->error, ref->value + ref->error, ref->set,
                             fmt_num(ref->value, 3), fmt_num(ref->error, 2));
    std::string body = fmt::format(
        "set title '{} {}'\nset xlabel 't u_inf/d'\nset ylabel 'velocity / u_inf'\nset key outside right\n"
        "set arrow from {},graph 0 to {},graph 1 nohead dt 2 lc rgb 'black'\n"
        "set label 'window' at {},graph 0.95 offset 1,0\nset xrange [0:{}]\n"
        "plot {}'{}' u 1:2 w l lw 1.5 t 'us', '' u 1:3 w l t 'us_seen', '' u 1:4 w l t \"u'x\", '' u 1:5 w l t \"u'px\", "
        "{} w l dt 3 lc rgb 'black' t 'mean us {}'\n",
        r.row.id.substr(0, 8), title, us->window_start, us->window_start, us->window_start, s.data["t"].back(), ref_band,
        dat.filename().string(), us->mean, value_pm(us->mean, us->err));
    if (gnuplot(dir, "ts_" + r.row.id, body, "800,400")) pngs.push_back("ts_" + r.row.id + ".png"), ++nts;
  }

  auto has = [&](const std::string& k) { return std::find(keys.begin(), keys.end(), k) != keys.end(); };
  std::string plots_md;
  // Slip and fluctuations against lambda/d, one line per resolution (Figs. 4-5).
  if (has("numerics.lambda_over_d")) {
    std::map<std::string, std::vector<const RunView*>> by_res;
    for (auto& r : v)
      if (r.stat("us")) by_res[r.spec.at("numerics.d_over_dx")].push_back(&r);
    std::string plot_us = "plot ", plot_f[4] = {"plot ", "plot ", "plot ", "plot "};
    const char* fobs[4] = {"ux", "uyz", "upx", "upyz"};
    for (auto& [res, runs] : by_res) {
      std::string name = fmt::format("lam_d{}.dat", res);
      std::ofstream f(dir / name);
      std::vector<const RunView*> sorted = runs;
      std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) {
        return num(a->spec, "numerics.lambda_over_d") < num(b->spec, "numerics.lambda_over_d");
      });
      f << "# lambda_over_d(inf->4) us us_err us_seen us_seen_err ux ux_err uyz uyz_err upx upx_err upyz upyz_err\n";
      for (auto* r : sorted) {
        f << lam_x(num(r->spec, "numerics.lambda_over_d"));
        for (auto o : {"us", "us_seen", "ux", "uyz", "upx", "upyz"}) {
          auto* s = r->stat(o);
          f << " " << (s ? s->mean : NAN) << " " << (s ? s->err : NAN);
        }
        f << "\n";
      }
      plot_us += fmt::format("'{}' u 1:2:3 w yerrorlines t 'us, d/Delta={}', '' u 1:4:5 w yerrorlines dt 2 t 'us_seen, d/Delta={}', ",
                             name, res, res);
      for (int i = 0; i < 4; ++i) plot_f[i] += fmt::format("'{}' u 1:{}:{} w yerrorlines t 'd/Delta={}', ", name, 6 + 2 * i, 7 + 2 * i, res);
    }
    // Reference lines for the base parameters of the first run.
    // The resolved set's us and us_seen (this project's set, else the paper's), then the correlations.
    std::vector<Reference> lines;
    if (!v.empty()) {
      for (auto o : {"us", "us_seen"})
        if (auto ref = preferred_resolved_reference(b, v.front().spec, o)) lines.push_back(*ref);
      for (auto& set : b)
        if (set.kind == "correlation")
          if (auto ref = reference_for(set, v.front().spec, "us")) lines.push_back(*ref);
    }
    std::string refs;
    for (auto& ref : lines) {
      const std::string what = ref.set + (ref.observable == "us" ? "" : " " + ref.observable);
      if (ref.error > 0)  // the benchmark's band: reference ± its error
        refs += fmt::format("'+' u 1:({}):({}) w filledcurves fs transparent solid 0.15 noborder lc rgb 'gray' t '{} ± {}', ",
                            ref.value - ref.error, ref.value + ref.error, what, fmt_num(ref.error, 2));
      refs += fmt::format("{} w l dt 4 t '{} {}', ", ref.value, what, fmt_num(ref.value, 3));
    }
    FlatSpec uni = v.empty() ? FlatSpec{} : v.front().spec;
    if (!uni.empty()) {
      uni["numerics.lambda_over_d"] = "inf";
      for (auto& set : b)
        if (set.model == "a3_uniform_mapping")
          for (auto& ref : references_for(set, uni)) refs += fmt::format("{} w l dt 3 lc rgb 'black' t 'eq. A3 {}', ", ref.value, fmt_num(ref.value, 4));
    }
    std::string xt = "set xtics ('1' 1, '1.5' 1.5, '2' 2, '2.5' 2.5, '3' 3, 'inf' 4)\nset xrange [0.8:4.2]\nset xlabel 'lambda/d'\n";
    if (by_res.size() &&
        gnuplot(dir, "slip_vs_lambda", xt + "set ylabel 'slip / u_inf'\nset key outside right\n" + plot_us + refs.substr(0, refs.size()) + "NaN notitle\n", "900,560"))
      plots_md += "### Slip against lambda/d per resolution\n\n![slip](slip_vs_lambda.png)\n\n";
    std::string mp = "set multiplot layout 2,2\n" + xt;
    for (int i = 0; i < 4; ++i) mp += fmt::format("set title \"{}' / u_inf\"\nset key top right\n{}NaN notitle\n", fobs[i], plot_f[i]);
    mp += "unset multiplot\n";
    if (by_res.size() && gnuplot(dir, "fluctuations_vs_lambda", mp, "1000,760"))
      plots_md += "### Fluctuations against lambda/d per resolution\n\n![fluctuations](fluctuations_vs_lambda.png)\n\n";
  }
  // Slip against phi per Re_inf (Fig. 6), with the correlations.
  if (has("suspension.solids_fraction")) {
    std::map<double, std::vector<const RunView*>> by_re;
    for (auto& r : v)
      if (r.stat("us")) by_re[num(r.spec, "suspension.re_inf")].push_back(&r);
    std::string p = "plot ", pf = "plot ";
    int k = 1;
    for (auto& [re, runs] : by_re) {
      std::string name = fmt::format("phi_re{}.dat", re);
      std::ofstream f(dir / name);
      std::vector<const RunView*> sorted = runs;
      std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) {
        return num(a->spec, "suspension.solids_fraction") < num(b->spec, "suspension.solids_fraction");
      });
      double g_rel = 0;  // Garside & Al-Dibouni's own uncertainty, drawn as a band
      for (auto& set : b)
        if (set.model == "garside_al_dibouni") g_rel = set.rel_error;
      f << "# phi us us_err us_seen us_seen_err ux ux_err upx upx_err garside rz garside_lo garside_hi\n";
      for (auto* r : sorted) {
        double phi = num(r->spec, "suspension.solids_fraction");
        f << phi;
        for (auto o : {"us", "us_seen", "ux", "upx"}) {
          auto* s = r->stat(o);
          f << " " << (s ? s->mean : NAN) << " " << (s ? s->err : NAN);
        }
        double g = garside_al_dibouni(phi, re);
        f << " " << g << " " << std::pow(1 - phi, richardson_zaki_n(re)) << " " << g * (1 - g_rel) << " " << g * (1 + g_rel) << "\n";
      }
      if (g_rel > 0)
        p += fmt::format("'{0}' u 1:12:13 w filledcurves fs transparent solid 0.15 noborder lc {1} t 'Garside-Al-Dibouni ± {2}%', ",
                         name, k, fmt_num(100 * g_rel, 2));
      p += fmt::format("'{0}' u 1:2:3 w yerrorlines lc {1} t 'us, Re_inf={2}', '{0}' u 1:10 w l dt 2 lc {1} t 'Garside-Al-Dibouni', "
                       "'{0}' u 1:11 w l dt 3 lc {1} t 'Richardson-Zaki', ",
                       name, k, re);
      pf += fmt::format("'{0}' u 1:6:7 w yerrorlines lc {1} t \"u'x Re_inf={2}\", '{0}' u 1:8:9 w yerrorlines dt 2 lc {1} t \"u'px Re_inf={2}\", ",
                        name, k, re);
      ++k;
    }
    if (!by_re.empty() && gnuplot(dir, "slip_vs_phi", "set xlabel 'phi'\nset ylabel 'us / u_inf'\nset key outside right\n" + p + "NaN notitle\n", "900,560"))
      plots_md += "### Slip against phi per Re_inf\n\n![slip vs phi](slip_vs_phi.png)\n\n";
    if (!by_re.empty() && gnuplot(dir, "fluctuations_vs_phi", "set xlabel 'phi'\nset ylabel 'fluctuation / u_inf'\nset key outside right\n" + pf + "NaN notitle\n", "900,560"))
      plots_md += "### Fluctuations against phi per Re_inf\n\n![fluctuations vs phi](fluctuations_vs_phi.png)\n\n";
  }

  Table res = results_table(v);
  std::vector<std::string> cols{"run", "status"};
  cols.insert(cols.end(), keys.begin(), keys.end());
  for (auto c : {"us", "us_err", "us_seen", "us_seen_err", "upx", "upx_err", "upyz", "upyz_err", "ux", "uyz", "window_start",
                 "n_eff", "core_seconds", "flags"})
    cols.push_back(c);
  md += "## Results\n\n" + md_escape_cols(res, cols) + "\n";
  std::vector<std::string> ccols{"run"};
  ccols.insert(ccols.end(), keys.begin(), keys.end());
  for (auto c : {"benchmark", "observable", "value", "err", "reference", "ref_err", "deviation_pct", "z", "note"}) ccols.push_back(c);
  md += "## Comparison with benchmarks\n\n" + md_escape_cols(cmp, ccols) + "\n";
  md += "## Cost and accuracy\n\nCore-seconds per d/u_inf simulated; error against the benchmark (a resolved set where one "
        "applies: this project's own first, then paper_resolved; else eq. A3, else Garside & Al-Dibouni) and against the finest setting (largest d/Delta) of the same "
        "lambda/d; `pareto` marks the settings no other setting beats in both cost and error.\n\n" +
        cost.render("md") + "\n";
  md += "## Plots\n\n" + plots_md;
  if (!pngs.empty()) {
    md += "### Time series (dashed line: start of the detected quasi-steady window)\n\n";
    for (auto& p : pngs) md += fmt::format("![{}]({})\n\n", p, p);
  }
  // Cross-section of one run: prefer lambda/d = 1.5 at the finest resolution.
  std::vector<const RunView*> order;
  for (auto& r : v) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(), [](auto* a, auto* b) {
    auto score = [](const RunView* r) {
      return (r->spec.at("numerics.lambda_over_d") == "1.5" ? 10.0 : 0.0) + num(r->spec, "numerics.d_over_dx");
    };
    return score(a) > score(b);
  });
  std::string caption;
  bool section = false;
  for (auto* r : order)
    if ((section = cross_section(*r, dir, caption))) break;
  md += "### Cross-section\n\n";
  md += section ? caption + "\n\n![cross-section](cross_section.png)\n"
                : "No run of this campaign has a snapshot (set `run.snapshot_every` > 0 in the spec; it is not part of the run "
                  "id, so adding it does not create new runs for finished ones).\n";
  fs::path out = dir / "report.md";
  write_file_atomic(out.string(), md);
  return out.string();
}

}  // namespace slurry::pipe
