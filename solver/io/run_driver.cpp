#include "io/run_driver.hpp"

#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "io/h5archive.hpp"
#include "io/series.hpp"
#include "io/snapshot.hpp"
#include "io/spec.hpp"
#include "scenes/lattice_units.hpp"
#include "scenes/periodic_settling.hpp"
#include "scenes/tank_scene.hpp"

namespace slurry {
namespace fs = std::filesystem;
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
void on_signal(int sig) { g_stop_signal = sig; }

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  // past a file-size limit (ulimit -f) writes fail with EFBIG and the run stops with a clear I/O
  // error (exit 4) instead of being killed by SIGXFSZ
  std::signal(SIGXFSZ, SIG_IGN);
}

void write_atomic(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream o(tmp, std::ios::trunc);
    o << text;
    o.flush();
    if (!o) throw io::IoError(fmt::format("{}: cannot write", tmp.string()));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw io::IoError(fmt::format("{}: cannot rename: {}", path.string(), ec.message()));
}

bool is_tank(const RunSpec& spec) { return spec.scene == "stirred_tank"; }

std::string resolved_spec_text(const RunSpec& spec, const LatticeUnits& lu) {
  YAML::Node root = YAML::Clone(spec.resolved);
  YAML::Node derived = YAML::Load(is_tank(spec) ? tank_units_json(spec, lu) : lattice_units_json(spec, lu));
  root["derived"] = derived;
  root["solver_version"] = SLURRY_VERSION;
  YAML::Emitter e;
  e << root;
  return std::string("# Fully resolved run spec written by slurry ") + SLURRY_VERSION + "\n" + e.c_str() + "\n";
}

std::string fmt_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--:--";
  const long t = std::lround(s);
  return fmt::format("{:02d}:{:02d}:{:02d}", t / 3600, (t / 60) % 60, t % 60);
}

double cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}
long peak_rss_bytes() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss * 1024L;
}

std::vector<fs::path> restart_files(const fs::path& dir) {
  std::vector<fs::path> v;
  std::error_code ec;
  if (!fs::exists(dir / "restart", ec)) return v;
  for (const auto& e : fs::directory_iterator(dir / "restart", ec)) {
    const auto name = e.path().filename().string();
    if (name.rfind("restart_", 0) == 0 && e.path().extension() == ".h5") v.push_back(e.path());
  }
  std::sort(v.begin(), v.end());  // zero-padded step numbers: lexical order is step order
  return v;
}

// What differs between the scenes the driver runs: the series' columns and row, the time unit.
void append_sample(io::SeriesWriter& w, PeriodicSettling& s) { w.append(s.sample()); }
void append_sample(io::SeriesWriter& w, TankScene& s) { w.append_row(s.sample_row()); }
std::string series_header(const PeriodicSettling&) { return io::kSeriesHeader; }
std::string series_header(const TankScene& s) { return s.series_header(); }
template <class S> constexpr const char* time_unit() {
  if constexpr (std::is_same_v<S, TankScene>) return TankScene::kTimeUnit;
  else return "d/u_inf";
}

template <class S>
struct Driver {
  RunSpec spec;
  LatticeUnits lu;
  fs::path dir;
  std::unique_ptr<S> scene;
  std::unique_ptr<io::SeriesWriter> series;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  double cpu0 = cpu_seconds();
  double cpu_before = 0, wall_before = 0;  // carried over from earlier attempts (progress only)
  std::int64_t step0 = 0;
  int threads = 1;

  void write_restart() {
    const fs::path path = dir / "restart" / fmt::format("restart_{:010d}.h5", scene->steps_done());
    io::H5Writer w(path.string(), "slurry-restart", 1);
    scene->save(w);
    w.put_i64("series_position", {series->rows(), series->bytes()});
    w.put_string("spec", resolved_spec_text(spec, lu));
    w.put_string("solver_version", SLURRY_VERSION);
    w.put("cost", {cpu_before + cpu_seconds() - cpu0, wall_before + elapsed()});
    w.commit();
    auto files = restart_files(dir);
    for (std::size_t i = 0; i + 3 < files.size(); ++i) fs::remove(files[i]);
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  void progress(const std::string& state, const std::string& message, bool line) {
    const double wall = elapsed();
    const std::int64_t done = scene->steps_done() - step0;
    const double sps = wall > 0 ? done / wall : 0.0;
    const double mlups = sps * double(lu.n_cells) * 1e-6;
    const double eta = sps > 0 ? double(lu.total_steps - scene->steps_done()) / sps : -1;
    const double t = double(scene->steps_done()) / lu.steps_per_time_unit;
    const double t_end = double(lu.total_steps) / lu.steps_per_time_unit;
    std::string msg = message;
    std::replace(msg.begin(), msg.end(), '"', '\'');
    write_atomic(dir / "progress.json",
                 fmt::format("{{\"state\": \"{}\", \"step\": {}, \"total_steps\": {}, \"t\": {:.4f}, \"t_end\": {:.4f}, "
                             "\"mlups\": {:.4f}, \"steps_per_s\": {:.3f}, \"eta_s\": {:.1f}, \"wall_s\": {:.3f}, "
                             "\"core_seconds\": {:.3f}, \"cell_updates\": {}, \"peak_rss_bytes\": {}, \"threads\": {}, "
                             "\"pid\": {}, \"message\": \"{}\"}}\n",
                             state, scene->steps_done(), lu.total_steps, t, t_end, mlups, sps, eta,
                             wall_before + wall, cpu_before + cpu_seconds() - cpu0,
                             scene->steps_done() * lu.n_cells, peak_rss_bytes(), threads, getpid(), msg));
    if (line)
      fmt::print(stderr, "[slurry] {:>9} step {}/{} ({:.0f}%)  t = {:.2f}/{:.2f} {}  {:.2f} MLUPS  {:.1f} steps/s  ETA {}\n",
                 state, scene->steps_done(), lu.total_steps, 100.0 * scene->steps_done() / std::max<std::int64_t>(1, lu.total_steps),
                 t, t_end, time_unit<S>(), mlups, sps, fmt_duration(eta));
  }

  int loop() {
    install_signal_handlers();
    auto last = std::chrono::steady_clock::now();
    progress("running", "", true);
    while (scene->steps_done() < lu.total_steps) {
      if (g_stop_signal) {
        write_restart();
        const std::string m = fmt::format("interrupted by signal {} at step {}; restart file written",
                                          int(g_stop_signal), scene->steps_done());
        progress("interrupted", m, true);
        spdlog::warn("{}", m);
        return kInterrupted;
      }
      scene->step_as_scheduled();  // the liquid's rho, u fields only on the steps sampled or snapshot below
      const std::int64_t s = scene->steps_done();
      if (!scene->failure().empty()) {
        const std::string m = "diverged: " + scene->failure();
        append_sample(*series, *scene);
        progress("diverged", m, true);
        spdlog::error("{}", m);
        return kDiverged;
      }
      if (lu.sample_due(s)) append_sample(*series, *scene);
      if constexpr (std::is_same_v<S, PeriodicSettling>) {
        if (lu.snapshot_due(s)) snapshot();
      } else if (scene->snapshot_due()) {
        scene->write_snapshot((dir / "snapshots").string());
      }
      if (s % lu.restart_interval == 0 || s == lu.total_steps) write_restart();
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last).count() >= spec.progress_every) {
        progress("running", "", true);
        last = now;
      }
    }
    progress("finished", "", true);
    spdlog::info("time per module: {}", scene->timing_report());
    return kFinished;
  }

  // Field snapshot: positions in units of d (dx = Delta/d), velocities / u_inf.
  void snapshot() {
    const auto& p = scene->particles();
    const auto& L = scene->lattice();
    auto scaled = [](const CellField& v, double by) {
      std::vector<double> out(v.begin(), v.end());
      for (double& x : out) x /= by;
      return out;
    };
    const auto ux = scaled(L.ux(), lu.u_inf), uy = scaled(L.uy(), lu.u_inf), uz = scaled(L.uz(), lu.u_inf);
    auto by_id = [&p](const std::vector<double>& v, double by) {  // snapshot row i is particle id i
      std::vector<double> out(v.size());
      for (std::size_t k = 0; k < v.size(); ++k) out[p.id[k]] = v[k] / by;
      return out;
    };
    const auto pux = by_id(p.ux, lu.u_inf), puy = by_id(p.uy, lu.u_inf), puz = by_id(p.uz, lu.u_inf);
    const auto px = by_id(p.x, lu.d), py = by_id(p.y, lu.d), pz = by_id(p.z, lu.d);
    io::SnapshotFields f{lu.nx, lu.ny, lu.nz, 1.0 / lu.d, ux.data(), uy.data(), uz.data(),
                         scene->solids_fraction_field().data(), p.size(), px.data(), py.data(), pz.data(),
                         pux.data(), puy.data(), puz.data(), 1.0};
    io::write_snapshot((dir / "snapshots").string(), scene->steps_done(),
                       double(scene->steps_done()) / lu.steps_per_time_unit, f);  // creates the directory
  }
};

void set_threads(const RunSpec& spec, int& threads) {
  if (spec.threads > 0) omp_set_num_threads(spec.threads);
  threads = omp_get_max_threads();
}

template <class F>
int guarded(F&& f) {
  try {
    return f();
  } catch (const SpecError& e) {
    fmt::print(stderr, "slurry: bad spec: {}\n", e.what());
    return kBadSpec;
  } catch (const io::CorruptFile& e) {
    fmt::print(stderr, "slurry: unreadable file: {}\n", e.what());
    return kIoError;
  } catch (const io::IoError& e) {
    fmt::print(stderr, "slurry: I/O error: {}\n", e.what());
    return kIoError;
  } catch (const fs::filesystem_error& e) {
    fmt::print(stderr, "slurry: I/O error: {}\n", e.what());
    return kIoError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "slurry: error: {}\n", e.what());
    return kIoError;
  }
}

}  // namespace

namespace {
LatticeUnits units_of(const RunSpec& spec) { return is_tank(spec) ? derive_tank_units(spec) : derive_lattice_units(spec); }

std::string scene_line(const RunSpec& spec, const LatticeUnits& lu, int threads) {
  if (is_tank(spec))
    return fmt::format("stirred tank {}x{}x{} cells, W = {} cells, Re = {}, tip speed {} (lattice units), tau = {:.5f}, "
                       "{:.0f} steps per revolution, {} steps, {} threads", lu.nx, lu.ny, lu.nz, spec.tank_side,
                       spec.tank_reynolds, spec.tank_tip_speed, lu.tau, lu.steps_per_time_unit, lu.total_steps, threads);
  return fmt::format("periodic settling box {}x{}x{} cells, {} particles (phi = {:.4f}), tau = {:.4f}, {} steps, {} threads",
                     lu.nx, lu.ny, lu.nz, lu.n_particles, lu.solids_fraction, lu.tau, lu.total_steps, threads);
}

template <class S>
int start(Driver<S>& d) {
  spdlog::info("{}", scene_line(d.spec, d.lu, d.threads));
  d.scene = std::make_unique<S>(d.spec, d.lu);
  d.scene->initialise();
  write_atomic(d.dir / "spec.yaml", resolved_spec_text(d.spec, d.lu));
  d.series = std::make_unique<io::SeriesWriter>((d.dir / "series.csv").string(), -1, 0, series_header(*d.scene).c_str());
  append_sample(*d.series, *d.scene);
  return d.loop();
}

template <class S>
int resume(Driver<S>& d, const std::string& dir_s, const std::vector<std::string>& overrides) {
  d.scene = std::make_unique<S>(d.spec, d.lu);
  io::SeriesWriter::check_columns((d.dir / "series.csv").string(), series_header(*d.scene));
  auto files = restart_files(d.dir);
  bool loaded = false;
  for (auto it = files.rbegin(); it != files.rend() && !loaded; ++it) {
    try {
      io::H5Reader r(it->string(), "slurry-restart", 1);
      d.scene->load(r);
      auto pos = r.get_i64("series_position");
      auto cost = r.get_f64("cost");
      d.cpu_before = cost.at(0), d.wall_before = cost.at(1);
      d.series = std::make_unique<io::SeriesWriter>((d.dir / "series.csv").string(), pos.at(1), pos.at(0), series_header(*d.scene).c_str());
      spdlog::info("resuming from {} at step {}", it->filename().string(), d.scene->steps_done());
      loaded = true;
    } catch (const std::runtime_error& e) {  // CorruptFile, or IoError for a file that vanished
      spdlog::warn("restart file {} is not usable ({}); falling back to the previous one", it->string(), e.what());
      d.scene = std::make_unique<S>(d.spec, d.lu);
    }
  }
  if (!loaded) {
    spdlog::warn("{}: no valid restart file; starting the run from the beginning", dir_s);
    d.scene->initialise();
    d.series = std::make_unique<io::SeriesWriter>((d.dir / "series.csv").string(), -1, 0, series_header(*d.scene).c_str());
    append_sample(*d.series, *d.scene);
  }
  // spec.yaml is written once; a resume rewrites it only to record an extension or retuning
  if (!overrides.empty()) write_atomic(d.dir / "spec.yaml", resolved_spec_text(d.spec, d.lu));
  d.step0 = d.scene->steps_done();
  return d.loop();
}

// The fields both scenes' drivers share, from one spec.
template <class S>
void fill(Driver<S>& d, const RunSpec& spec, const LatticeUnits& lu, const fs::path& dir) {
  d.spec = spec, d.lu = lu, d.dir = dir;
  set_threads(d.spec, d.threads);
}
}  // namespace

int run_new(const std::string& spec_path, const std::string& out_dir, const std::vector<std::string>& overrides) {
  return guarded([&] {
    const RunSpec spec = load_run_spec(spec_path, overrides);
    const LatticeUnits lu = units_of(spec);  // refuses unstable parameters before anything is written
    std::error_code ec;
    if (fs::exists(fs::path(out_dir) / "spec.yaml", ec))
      throw io::IoError(fmt::format("{} already holds a run; use 'slurry resume {}' or another --out", out_dir, out_dir));
    fs::create_directories(fs::path(out_dir) / "restart");
    if (is_tank(spec)) {
      Driver<TankScene> d;
      fill(d, spec, lu, out_dir);
      return start(d);
    }
    Driver<PeriodicSettling> d;
    fill(d, spec, lu, out_dir);
    return start(d);
  });
}

int run_resume(const std::string& dir_s, const std::vector<std::string>& overrides) {
  return guarded([&] {
    // a resume may extend the run and change what the schema marks physics: false (threads, output
    // intervals); anything else is a new run
    std::vector<std::string> allowed = {"run.duration"};
    for (const auto& k : schema_keys())
      if (!schema_changes_physics(k)) allowed.push_back(k);
    for (const auto& o : overrides) {
      const auto key = o.substr(0, o.find('='));
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
        throw SpecError(fmt::format("--set {}: resume may change only {}; a changed physics key is a new run", key, list));
      }
    }
    const fs::path dir = dir_s;
    if (!fs::exists(dir / "spec.yaml")) throw io::IoError(fmt::format("{}: no spec.yaml: not a run directory", dir_s));
    const RunSpec spec = load_run_spec((dir / "spec.yaml").string(), overrides);
    const LatticeUnits lu = units_of(spec);
    if (is_tank(spec)) {
      Driver<TankScene> d;
      fill(d, spec, lu, dir);
      return resume(d, dir_s, overrides);
    }
    if (spec.u_inf_auto) {  // auto must give the velocity the run started with (another version may not)
      const YAML::Node started = YAML::LoadFile((dir / "spec.yaml").string())["derived"]["u_inf_lattice"];
      if (started && std::abs(started.as<double>() - lu.u_inf) > 1e-12 * lu.u_inf)
        throw SpecError(fmt::format(
            "numerics.u_inf_lattice = auto: the run started at {:.17g}, this solver's auto gives {:.17g} (another "
            "version?); resume it with the solver that started it, or start a new run", started.as<double>(), lu.u_inf));
    }
    Driver<PeriodicSettling> d;
    fill(d, spec, lu, dir);
    return resume(d, dir_s, overrides);
  });
}

}  // namespace slurry
