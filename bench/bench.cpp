#include "bench.hpp"
#include "bench_cores.hpp"
#include "bench_particles.hpp"
#include "bench_resolved.hpp"
#include "bench_tank.hpp"
#include "bench_stats.hpp"
#include "particle_workload.hpp"
#include "roofline.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <optional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "coupling/coupling.hpp"
#include "io/spec.hpp"
#include "lattice/lattice.hpp"
#include "particles/contacts.hpp"
#include "particles/neighbour_search.hpp"
#include "particles/packing.hpp"
#include "scenes/lattice_units.hpp"
#include "scenes/periodic_settling.hpp"

namespace slurry::bench {
namespace {

using Clock = std::chrono::steady_clock;


// Seconds per call of f, best-of style samples: each sample times `calls` calls.
std::vector<double> time_calls(const std::function<void()>& f, int calls, int reps) {
  f();  // warm up (page faults, caches)
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    for (int c = 0; c < calls; ++c) f();
    t.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / calls);
  }
  return t;
}

// The probe and stream19's update-19 + SW prefetch rebuilt (roofline.hpp), sampled alternately in one
// run. The two share that program's loop, so the ratio of their medians compares the layouts and
// splits (it should be 0.95-1.05); whether the probe reaches what the memory gives is the program's
// own figure's question (--stream19, roofline_over_stream19_program).
struct RooflineResult { Stats probe, stream19; };
RooflineResult roofline_mlups(std::int64_t n, int reps) {
  RooflineProbe probe(n);
  StreamUpdate19 reference(n);
  probe.sweep(), reference.sweep();  // warm up (page faults, huge-page promotion)
  std::vector<double> a, b;
  for (int r = 0; r < reps; ++r) a.push_back(probe.sample()), b.push_back(reference.sample());
  return {stats(a), stats(b)};
}

// Bytes per cell update of the in-place (AA) lattice step as the scene runs it between samples:
// the 19 populations read and written back in place, no rho, u fields (Lattice::step with
// write_fields = false: the scene writes them only on the steps it samples, 1 in 5 at the default
// run.sample_every). Coupled: + phi_c, previous phi_c and the 3 force components read (the phi_c
// neighbours of the gradient come from cache).
constexpr double kLatticeBytes = 19 * 8 * 2;                    // 304
constexpr double kLatticeBytesCoupled = kLatticeBytes + 5 * 8;  // 344

struct LatticeResult {
  int size;
  Stats mlups, coupled_mlups, fraction, coupled_fraction, probe;  // probe: the samples the fractions are over
  double lbm_ref = -1, lbm_ref_ext = -1;
  Stats probe_same, fraction_same, coupled_fraction_same;  // over the probe of the lattice's own cells
};

// Each repetition times a roofline sample and then the lattice, single phase and coupled, back to
// back, so every fraction of the roofline is a same-moment ratio; an even number of steps per
// sample weighs both AA step kinds equally. same_cells: a probe of as many cells as the lattice,
// sampled beside `roof` (the same object where the sizes agree: its samples then serve both).
LatticeResult lattice_bench(LatticeGrid g, int reps, int steps, RooflineProbe& roof, RooflineProbe& same_cells) {
  const int size = g.nx;
  Lattice lat(g, 0.55, 0.1875);
  LatticeSources none;
  const auto n = g.n();
  const CoupledFields fields(n);
  const LatticeSources s = fields.sources();
  steps += steps % 2;
  auto mlups = [&](const LatticeSources& src) {
    const auto t0 = Clock::now();
    for (int c = 0; c < steps; ++c) lat.step(src, false);
    return double(steps) * double(n) / std::chrono::duration<double>(Clock::now() - t0).count() * 1e-6;
  };
  lat.step(none, false), lat.step(s, false);  // warm up (page faults, caches)
  const bool own = &same_cells != &roof;
  if (own) same_cells.sample(1);  // its first sweep faults its pages in
  // bytes moved per second over the probe's
  auto fraction = [](double mlups, double bytes, double probe) { return mlups * bytes / (probe * kProbeBytesPerUpdate); };
  std::vector<double> m, mc, fr, frc, rs, ss, fs, fsc;
  for (int r = 0; r < reps; ++r) {
    const double R = roof.sample(), Rs = own ? same_cells.sample() : R;
    const double a = mlups(none), b = mlups(s);
    m.push_back(a), mc.push_back(b), rs.push_back(R), ss.push_back(Rs);
    fr.push_back(fraction(a, kLatticeBytes, R)), frc.push_back(fraction(b, kLatticeBytesCoupled, R));
    fs.push_back(fraction(a, kLatticeBytes, Rs)), fsc.push_back(fraction(b, kLatticeBytesCoupled, Rs));
  }
  return {size, stats(m), stats(mc), stats(fr), stats(frc), stats(rs), -1, -1, stats(ss), stats(fs), stats(fsc)};
}

// The row kernels per step parity (Lattice::Kernels), A/B in one run at one size: MLUPS of the
// parity-0 (shifted) and parity-1 (local) steps apart, single phase and coupled, for each build of
// the kernels; medians over `reps` samples of `steps` steps, the choices interleaved in each sample.
std::string kernel_choice_json(int size, int reps, int steps) {
  const char* names[2] = {"avx2", "avx512"};
  const int kinds = Lattice::avx512_available() ? 2 : 1;
  LatticeGrid g{size, size, size};
  const CoupledFields fields(g.n());
  const LatticeSources coupled = fields.sources(), none;
  std::vector<double> m[2][2][2];  // [kernels][coupled][parity]
  std::vector<Lattice> lats;
  for (int k = 0; k < kinds; ++k) {
    lats.emplace_back(g, 0.55, 0.1875);
    const auto kind = k ? Lattice::Kernels::avx512 : Lattice::Kernels::avx2;
    lats.back().select_kernels(kind, kind);
    lats.back().step(none, false), lats.back().step(coupled, false);  // warm up
  }
  for (int r = 0; r < reps; ++r)
    for (int k = 0; k < kinds; ++k)
      for (int c = 0; c < 2; ++c) {
        double t[2] = {0, 0};
        for (int i = 0; i < 2 * steps; ++i) {
          const int parity = lats[k].parity();
          const auto t0 = Clock::now();
          lats[k].step(c ? coupled : none, false);
          t[parity] += std::chrono::duration<double>(Clock::now() - t0).count();
        }
        for (int p = 0; p < 2; ++p) m[k][c][p].push_back(double(steps) * double(g.n()) / t[p] * 1e-6);
      }
  const auto chosen = Lattice::default_kernels(g);  // the constructor's choice (SLURRY_LATTICE_KERNELS or auto)
  std::string out = fmt::format("\"lattice_kernels\": {{\"cells_per_side\": {}, \"default\": {{\"parity0\": \"{}\", \"parity1\": \"{}\"}}",
                                size, names[int(chosen[0] == Lattice::Kernels::avx512)], names[int(chosen[1] == Lattice::Kernels::avx512)]);
  for (int k = 0; k < kinds; ++k)
    out += fmt::format(", \"{}\": {{\"single_phase_mlups\": {{\"parity0\": {}, \"parity1\": {}}}, "
                       "\"coupled_mlups\": {{\"parity0\": {}, \"parity1\": {}}}}}",
                       names[k], json(stats(m[k][0][0])), json(stats(m[k][0][1])), json(stats(m[k][1][0])),
                       json(stats(m[k][1][1])));
  return out + "}";
}

// Runs one of ../shared/tools/lbmperf's programs (`program args`) at `threads` threads, pinned as its
// README runs them, on every CPU (taskset: a child inherits the calling thread's CPU set, which the
// bench's core scaling narrows), and returns its output, or nothing if it did not run.
std::string lbmperf_output(const std::string& program, const std::string& args, int threads) {
  const std::string cmd = fmt::format(
      "OMP_NUM_THREADS={} OMP_PROC_BIND=close OMP_PLACES=cores taskset -c 0-$(($(nproc --all) - 1)) '{}' {} 2>/dev/null",
      threads, program, args);
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return {};
  std::string text;
  char buf[512];
  while (fgets(buf, sizeof buf, pipe)) text += buf;
  return pclose(pipe) == 0 ? text : std::string();
}

// The number after "med" on the first line of `text` containing `marker`, or -1 where there is no
// such line, no "med" on it, or no positive finite number after it.
double median_after(const std::string& text, const std::string& marker) {
  const auto at = text.find(marker);
  if (at == std::string::npos) return -1;
  const std::string line = text.substr(at, text.find('\n', at) - at);
  const auto med = line.find("med");
  if (med == std::string::npos) return -1;
  const double v = std::strtod(line.c_str() + med + 3, nullptr);
  return std::isfinite(v) && v > 0 ? v : -1;
}

// lbm_ref's median MLUPS for `kernel size 20 3`.
double lbm_ref_mlups(const std::string& path, const std::string& kernel, int size, int threads) {
  return median_after(lbmperf_output(path, fmt::format("{} {} 20 3", kernel, size), threads), "MLUPS");
}

// stream19's in-place update over 2^21 cells, prefetching kPrefetchDistance doubles ahead
// (`update-19 + SW prefetch`, the variant the probe is) or not (`update-19 (in place`), median GB/s as MLUPS
// (* 1000 / 304 B per cell), -1 where missing (with a warning). One run of the program gives both.
struct Stream19Program { double prefetch = -1, plain = -1; };
Stream19Program stream19_mlups(const std::string& path, int threads) {
  const std::string text = lbmperf_output(path, fmt::format("2097152 6 {}", kPrefetchDistance), threads);
  if (text.empty()) {
    spdlog::warn("bench: --stream19 {} did not run (see ../shared/tools/lbmperf)", path);
    return {};
  }
  auto mlups = [&](const char* marker) {
    const double gbs = median_after(text, marker);
    if (gbs <= 0) spdlog::warn("bench: --stream19 {} printed no median for '{}'", path, marker);
    return gbs > 0 ? gbs * 1000.0 / kProbeBytesPerUpdate : -1;
  };
  return {mlups("update-19 + SW prefetch"), mlups("update-19 (in place")};
}

RunSpec spec_for(double d_over_dx, double lambda_over_d) {
  return parse_run_spec("scene: periodic_settling\n",
                        {fmt::format("numerics.d_over_dx={}", d_over_dx), fmt::format("numerics.lambda_over_d={}", lambda_over_d)},
                        "bench");
}

struct ParticleResult { double d, lambda; Stats coupling_ups, contacts_ups; double stencil_cells; };

// Particle updates per second at the base case (2310 particles): coupling = map volume,
// interpolate u and phi, drag, spread force; contacts = neighbour search, soft sphere, lubrication.
ParticleResult particle_bench(double d, double lambda, int reps, int steps) {
  const RunSpec spec = spec_for(d, lambda);
  const LatticeUnits lu = derive_lattice_units(spec);
  ParticleWorkload w(lu);
  const auto& p = w.p;
  auto coupling = [&] { w.coupling(); };
  auto contacts = [&] { w.contacts(); };
  auto tc = time_calls(coupling, steps, reps), tn = time_calls(contacts, steps, reps);
  for (double& x : tc) x = double(p.size()) / x;
  for (double& x : tn) x = double(p.size()) / x;
  const int W = static_cast<int>(std::floor(2 * lu.lambda)) + 2;
  return {d, lambda, stats(tc), stats(tn), double(W) * W * W};
}

// The per-size lattice entries of one thread count: fractions of the probe sampled just before, per
// repetition; after the first thread count its speedup (ratio of medians); with --lbm-ref the plain
// AA kernels' MLUPS at this size, and ours over them (medians).
std::string lattice_json(const std::vector<LatticeResult>& lat, const std::vector<LatticeResult>& first_lat,
                         const std::vector<int>& threads, std::size_t ti) {
  std::string lat_json;
  for (std::size_t li = 0; li < lat.size(); ++li) {
    const auto& l = lat[li];
    std::string speedup;
    if (ti > 0 && li < first_lat.size())
      speedup = fmt::format(", \"speedup_vs_{}_threads\": {{\"single_phase\": {:.3f}, \"coupled\": {:.3f}}}",
                            threads[0], l.mlups.median / first_lat[li].mlups.median,
                            l.coupled_mlups.median / first_lat[li].coupled_mlups.median);
    std::string ref;
    if (l.lbm_ref > 0)
      ref = fmt::format(",\n     \"lbm_ref_aa_mlups\": {:.4g}, \"lbm_ref_aa_ext_mlups\": {:.4g}, "
                        "\"fraction_of_lbm_ref_aa\": {:.3f}, \"coupled_fraction_of_lbm_ref_aa_ext\": {:.3f}",
                        l.lbm_ref, l.lbm_ref_ext, l.mlups.median / l.lbm_ref, l.coupled_mlups.median / l.lbm_ref_ext);
    const std::string same = fmt::format(",\n     \"probe_mlups_same_cells\": {}, \"fraction_of_probe_same_cells\": {}, "
                                         "\"coupled_fraction_of_probe_same_cells\": {}",
                                         json(l.probe_same), json(l.fraction_same), json(l.coupled_fraction_same));
    lat_json += fmt::format("{}    {{\"cells_per_side\": {}, \"mlups\": {}, \"coupled_mlups\": {},\n"
                            "     \"fraction_of_roofline\": {}, \"coupled_fraction_of_roofline\": {}{}{}{}}}",
                            lat_json.empty() ? "" : ",\n", l.size, json(l.mlups), json(l.coupled_mlups),
                            json(l.fraction), json(l.coupled_fraction), same, speedup, ref);
  }
  return lat_json;
}

}  // namespace

std::string run(const Options& o) {
  std::string out = "[\n";
  const std::int64_t roof_cells = o.quick ? 32 * 32 * 32 : 128 * 128 * 128;
  const int steps = o.quick ? 2 : 5;
  // The first large sweep of a process runs several times slower than later ones here (page faults,
  // huge-page promotion): one discarded probe at the largest thread count first.
  omp_set_num_threads(*std::max_element(o.threads.begin(), o.threads.end()));
  roofline_mlups(roof_cells, 2);
  std::vector<LatticeResult> first_lat;  // the first thread count's lattice figures, for the speedup
  for (std::size_t ti = 0; ti < o.threads.size(); ++ti) {
    const int th = o.threads[ti];
    omp_set_num_threads(th);
    spdlog::info("bench: {} thread(s): roofline probe ({} cells)", th, roof_cells);
    const RooflineResult roofs = roofline_mlups(roof_cells, o.repetitions);
    const Stats& roof = roofs.probe;
    const Stream19Program s19 = o.stream19.empty() ? Stream19Program{} : stream19_mlups(o.stream19, th);  // right after the probe
    spdlog::info("bench: {} thread(s): probe {:.1f} MLUPS, stream19 update-19 + SW prefetch rebuilt {:.1f} MLUPS (median; ratio {:.3f}, dimensionless)",
                 th, roof.median, roofs.stream19.median, roof.median / roofs.stream19.median);
    std::vector<LatticeResult> lat;
    {
      RooflineProbe probe(roof_cells);
      for (int n : o.sizes) {
        spdlog::info("bench: {} thread(s): lattice {}^3", th, n);
        // a probe of the lattice's own cells beside the memory's: where the populations (partly) fit in
        // a cache (64^3: 38 MiB) it reads well above the memory's limit, and the step's limit is that
        const LatticeGrid g{n, n, n};
        std::optional<RooflineProbe> own;
        if (g.n() != probe.cells()) own.emplace(g.n());
        lat.push_back(lattice_bench(g, o.repetitions, n >= 192 ? std::max(1, steps / 2) : steps, probe, own ? *own : probe));
        if (!o.lbm_ref.empty()) {  // the independent kernels, right after ours
          lat.back().lbm_ref = lbm_ref_mlups(o.lbm_ref, "aa", n, th);
          lat.back().lbm_ref_ext = lbm_ref_mlups(o.lbm_ref, "aa_ext", n, th);
          if (lat.back().lbm_ref <= 0) spdlog::warn("bench: --lbm-ref {} did not run (see ../shared/tools/lbmperf)", o.lbm_ref);
        }
      }
    }
    if (ti == 0) first_lat = lat;
    const auto& mid = lat[std::min<std::size_t>(1, lat.size() - 1)];
    // this thread count's probe, yardsticks and lattice entries: the head of its object in both modes
    const std::string head_json = fmt::format(
        "  {{\"threads\": {}, \"roofline_mlups\": {}, \"roofline_bytes_per_update\": {:.0f},\n"
        "   \"stream19_update19_mlups\": {}, \"roofline_over_stream19\": {:.3f},{}\n"
        "   \"lattice_mlups\": {:.4g}, \"lattice_coupled_mlups\": {:.4g}, \"bytes_per_update\": {:.0f}, "
        "\"bytes_per_update_coupled\": {:.0f},\n   \"lattice\": [\n{}\n   ],\n",
        th, json(roof), kProbeBytesPerUpdate, json(roofs.stream19), roof.median / roofs.stream19.median,
        (s19.prefetch > 0 ? fmt::format(" \"stream19_program_mlups\": {:.4g}, \"roofline_over_stream19_program\": {:.3f},",
                                        s19.prefetch, roof.median / s19.prefetch) : "") +
            (s19.plain > 0 ? fmt::format(" \"stream19_program_plain_mlups\": {:.4g},", s19.plain) : ""),
        mid.mlups.median, mid.coupled_mlups.median, kLatticeBytes, kLatticeBytesCoupled,
        lattice_json(lat, first_lat, o.threads, ti));
    const char* sep = ti + 1 < o.threads.size() ? "," : "";
    if (o.lattice_only) {  // the probe, the yardsticks, the sizes and the kernels' A/B: nothing else
      out += head_json + "   " + kernel_choice_json(o.quick ? 16 : 128, o.repetitions, o.quick ? 1 : 4) + "}" + sep + "\n";
      continue;
    }
    std::vector<ParticleResult> part;
    for (double d : {0.75, 1.0, 2.0})
      for (double l : {1.0, 1.5, 3.0}) {
        spdlog::info("bench: {} thread(s): particles d/Delta {} lambda/d {}", th, d, l);
        part.push_back(particle_bench(d, l, o.repetitions, o.quick ? 2 : 20));
      }
    // the full base-case step, by module
    spdlog::info("bench: {} thread(s): base-case step", th);
    const RunSpec spec = spec_for(1.0, 1.5);
    const LatticeUnits lu = derive_lattice_units(spec);
    PeriodicSettling scene(spec, lu);
    scene.initialise();
    const int base_steps = o.quick ? 20 : 500;
    const auto t0 = Clock::now();
    for (int s = 0; s < base_steps; ++s) scene.step_as_scheduled();
    const double per_step = std::chrono::duration<double>(Clock::now() - t0).count() / base_steps;
    // The lattice alone on the base-case box (24 x 12 x 12 cells at d = Delta: 3456 cells, 0.5 MiB of
    // populations, in L2), against a probe of as many cells: a cache's speed, not the memory's.
    const LatticeGrid box{lu.nx, lu.ny, lu.nz};
    RooflineProbe box_probe(box.n());
    const LatticeResult box_lat = lattice_bench(box, o.repetitions, o.quick ? 20 : 400, box_probe, box_probe);
    std::string part_json;
    for (const auto& r : part)
      part_json += fmt::format("{}    {{\"d_over_dx\": {}, \"lambda_over_d\": {}, \"stencil_cells\": {:.0f}, "
                               "\"coupling_updates_per_s\": {}, \"contacts_updates_per_s\": {}}}",
                               part_json.empty() ? "" : ",\n", r.d, r.lambda, r.stencil_cells, json(r.coupling_ups),
                               json(r.contacts_ups));
    const auto& base = part[4];  // d = Delta, lambda = 1.5 d
    const double combined = 1.0 / (1.0 / base.coupling_ups.median + 1.0 / base.contacts_ups.median);
    // the particle half (bench_particles.cpp): a larger box, the scaling table, the memory count
    std::string particle_extra = particles_large_box_json(o.repetitions, o.quick);
    if (o.scaling) particle_extra += ",\n   " + scaling_json(o.repetitions, o.quick, th);
    if (ti == 0) particle_extra += ",\n   " + memory_json();
    particle_extra += ",\n   " + resolved_json(o.repetitions, o.quick, roof.median);
    particle_extra += ",\n   " + tank_json(o.repetitions, o.quick);
    particle_extra += ",\n   " + kernel_choice_json(o.quick ? 16 : 128, o.repetitions, o.quick ? 1 : 4);
    if (th > 1) particle_extra += ",\n   " + core_scaling_json(th, o.repetitions, o.quick, o.sizes);
    if (th > 1) particle_extra += ",\n   " + work_split_json(th, o.repetitions, o.quick);
    std::string modules;
    double total = 0;
    for (double t : scene.timings().seconds) total += t;
    for (int m = 0; m < kModules; ++m)
      modules += fmt::format("{}\"{}\": {:.4g}", m ? ", " : "", kModuleNames[m], scene.timings().seconds[m] / base_steps);
    out += head_json + fmt::format(
        "   \"particle_updates_per_second\": {:.4g},\n   \"particles\": [\n{}\n   ],\n"
        "   \"base_case\": {{\"seconds_per_step\": {:.4g}, \"seconds_per_d_over_u_inf\": {:.4g}, "
        "\"seconds_per_step_by_module\": {{{}}},\n     \"lattice_alone\": {{\"cells\": [{}, {}, {}], \"mlups\": {}, \"coupled_mlups\": {}, "
        "\"probe_mlups_same_cells\": {}, \"fraction_of_probe\": {}, \"coupled_fraction_of_probe\": {}}}}},\n   {}}}{}\n",
        combined, part_json, per_step, per_step * lu.steps_per_time_unit, modules, box.nx, box.ny, box.nz, json(box_lat.mlups),
        json(box_lat.coupled_mlups), json(box_lat.probe), json(box_lat.fraction), json(box_lat.coupled_fraction), particle_extra, sep);
  }
  return out + "]\n";
}

}  // namespace slurry::bench
