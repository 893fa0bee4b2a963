#include "bench_cores.hpp"
#include "bench_stats.hpp"
#include "particle_workload.hpp"

#include <omp.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "io/spec.hpp"
#include "lattice/lattice.hpp"
#include "parallel/work_split.hpp"
#include "scenes/lattice_units.hpp"
#include "scenes/periodic_settling.hpp"

namespace slurry::bench {
namespace {

using Clock = std::chrono::steady_clock;


// The calling thread's CPUs (the first `want` of them) and a way to pin it and to undo that.
struct Affinity {
  cpu_set_t all;
  std::vector<int> cpus;
  explicit Affinity(int want) {
    CPU_ZERO(&all);
    sched_getaffinity(0, sizeof all, &all);
    for (int c = 0; c < CPU_SETSIZE && int(cpus.size()) < want; ++c)
      if (CPU_ISSET(c, &all)) cpus.push_back(c);
  }
  static bool pin(int cpu) {
    cpu_set_t s;
    CPU_ZERO(&s);
    CPU_SET(cpu, &s);
    return sched_setaffinity(0, sizeof s, &s) == 0 && sched_getcpu() == cpu;
  }
  bool release() const { return sched_setaffinity(0, sizeof all, &all) == 0; }
};

struct Scaling { std::vector<Stats> per_core; Stats threads, speedup_over_mean_core, efficiency; };

// rate(): one sample of the work's rate (units per second) with the current thread count. Throws
// std::runtime_error if the calling thread cannot be pinned.
Scaling measure(const Affinity& aff, int threads, int reps, const std::function<double()>& rate) {
  const std::size_t C = aff.cpus.size();
  std::vector<std::vector<double>> core(C);
  std::vector<double> all, speedup, efficiency;
  for (int r = 0; r < reps; ++r) {
    double sum = 0;
    omp_set_num_threads(1);
    for (std::size_t c = 0; c < C; ++c) {
      if (!Affinity::pin(aff.cpus[c])) throw std::runtime_error(fmt::format("cannot pin to CPU {}", aff.cpus[c]));
      const double x = rate();
      core[c].push_back(x), sum += x;
    }
    if (!aff.release()) throw std::runtime_error("cannot restore the CPU affinity");
    omp_set_num_threads(threads);
    const double x = rate();
    all.push_back(x), speedup.push_back(x / (sum / double(C))), efficiency.push_back(x / sum);
  }
  Scaling s;
  for (auto& v : core) s.per_core.push_back(stats(v));
  s.threads = stats(all), s.speedup_over_mean_core = stats(speedup), s.efficiency = stats(efficiency);
  return s;
}

std::string scaling_json(const Affinity& aff, const Scaling& s, const char* unit) {
  std::string cores;
  for (std::size_t c = 0; c < s.per_core.size(); ++c)
    cores += fmt::format("{}{{\"cpu\": {}, \"{}\": {}}}", c ? ", " : "", aff.cpus[c], unit, json(s.per_core[c]));
  return fmt::format("{{\"one_thread_per_core\": [{}], \"threads_{}\": {}, \"speedup_over_mean_core\": {}, "
                     "\"efficiency_over_sum_of_cores\": {}}}",
                     cores, unit, json(s.threads), json(s.speedup_over_mean_core), json(s.efficiency));
}

// What the cores can give each other, measured like the workloads below: two probes of pure
// arithmetic, a fixed amount of it split between the threads, in operations per second.
// - throughput: 48 independent chains (x = x * a + b, in 12 AVX2 vectors: 6 cycles of multiply and
//   add latency times 2 units), enough to keep the floating-point units busy: T cores of their own
//   give T times one, while two hardware threads of one physical core share its units and give
//   well under 2x. (With 64 chains, 16 vectors and the constants did not fit the 16 registers.)
// - latency: one dependent square-root chain per thread, bound by the unit's latency, not its
//   throughput: about T times one either way.
// So throughput well under T with latency near T says the CPUs are hardware threads of one core,
// where no arithmetic-bound work can reach T times one thread. A virtual machine need not say so:
// on the development VM on 2026-12-17 lscpu showed 1 thread per core while the first version of
// these probes (64 chains) gave 1.33x and 1.96x (and independent square roots 1.04x). An hour later,
// with two cores of its own, this version gave 2.51x and 1.99x: over 2x because one pinned core
// then ran at 0.6 of the other alone, not together; the per-core rates in the output show that.
constexpr int kChains = 48;  // 12 AVX2 vectors and the 2 constants: 14 of the 16 registers, no spills
std::function<double()> compute_rate(bool latency, bool quick) {
  return [latency, quick] {
    auto run = [latency](std::int64_t total) {
      double sink = 0;
#pragma omp parallel reduction(+ : sink)
      {
        const std::int64_t per = total / omp_get_num_threads();
        if (latency) {
          double x = 1.5 + omp_get_thread_num();
          for (std::int64_t i = 0; i < per; ++i) x = std::sqrt(x + 1.0);
          sink += x;
        } else {
          double x[kChains];
          for (int j = 0; j < kChains; ++j) x[j] = 1.0 + 1e-3 * j;
          for (std::int64_t i = 0; i < per; ++i)
            for (int j = 0; j < kChains; ++j) x[j] = x[j] * 0.999999 + 1e-6;  // fixed point 1: no subnormals
          for (int j = 0; j < kChains; ++j) sink += x[j];
        }
      }
      if (!(sink > 0)) throw std::runtime_error("compute probe: no result");  // keeps the loops
    };
    const std::int64_t total = quick ? (1 << 16) : latency ? (1 << 23) : (1 << 21);  // ~20 ms on one core
    run(total / 8);  // wakes the team and the core
    const auto t0 = Clock::now();
    run(total);
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return double(total) * (latency ? 1.0 : 2.0 * kChains) / seconds;  // operations per second
  };
}

// One-way time for a cache line to pass between the first two CPUs (ns): a ping-pong of one atomic
// counter, each side waiting for the other's value. The particles in the base-case box pass stencils,
// plane lists, phi and forces between the cores every step (its 12 planes give each thread 6, and
// half the stencils reach the other thread's planes), so their 2-thread speedup follows this. On
// 2026-12-17 the development VM switched within minutes between 76-90 ns (base box 1.75-1.91x the
// mean core) and 234-276 ns (1.54-1.60x); kSlowTransferNs lies between the two. One sample per rep.
constexpr double kSlowTransferNs = 150;
Stats cache_line_transfer_ns(const Affinity& aff, int reps, bool quick) {
  const int rounds = quick ? 4000 : 22000, warm = 2000;  // 20000 timed: ~4 ms at 100 ns
  std::vector<double> ns;
  for (int r = 0; r < reps; ++r) {
    alignas(64) std::atomic<int> line{0};
    bool pinned_b = false;  // a failed pin answers the first ping with -1 and stops
    std::thread b([&] {
      pinned_b = Affinity::pin(aff.cpus[1]);
      for (int i = 0; i < rounds; ++i) {
        while (line.load(std::memory_order_acquire) != 2 * i + 1) {}
        line.store(pinned_b ? 2 * i + 2 : -1, std::memory_order_release);
        if (!pinned_b) return;
      }
    });
    const bool pinned_a = Affinity::pin(aff.cpus[0]);
    auto t0 = Clock::now();
    bool ok = true;
    for (int i = 0; i < rounds && ok; ++i) {
      if (i == warm) t0 = Clock::now();  // the first rounds wait for b to start and settle on its CPU
      line.store(2 * i + 1, std::memory_order_release);
      int v;
      while ((v = line.load(std::memory_order_acquire)) != 2 * i + 2 && v != -1) {}
      ok = v != -1;
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    b.join();
    if (!pinned_a || !pinned_b || !ok || !aff.release())
      throw std::runtime_error(fmt::format("cannot pin to CPUs {} and {}", aff.cpus[0], aff.cpus[1]));
    ns.push_back(seconds / (2.0 * (rounds - warm)) * 1e9);
  }
  return stats(ns);
}

}  // namespace

std::string core_scaling_json(int threads, int reps, bool quick, const std::vector<int>& lattice_sizes) {
  const Affinity aff(threads);
  if (int(aff.cpus.size()) < threads) return "\"core_scaling\": null";  // fewer CPUs than threads
  // Worker threads inherit the affinity of the thread that creates them: create the team unpinned.
  omp_set_num_threads(threads);
#pragma omp parallel
  { [[maybe_unused]] volatile int team = omp_get_thread_num(); }
  spdlog::info("bench: core scaling: 1 thread on each of CPUs {} and {} threads, particles and lattice {}^3",
               fmt::join(aff.cpus, ", "), threads, fmt::join(lattice_sizes, "^3, "));
  // particles: coupling and contacts at d = Delta, lambda = 1.5 d, particle updates per second, in
  // the base-case box (24 x 12 x 12 cells, 2310 particles) and in one twice as large per side
  auto particle_rate = [&](int factor) {
    const RunSpec spec = parse_run_spec("scene: periodic_settling\n",
                                        {"numerics.d_over_dx=1", "numerics.lambda_over_d=1.5",
                                         fmt::format("suspension.d_over_nx={}", 1.0 / (24.0 * factor))},
                                        "bench");
    auto w = std::make_shared<ParticleWorkload>(derive_lattice_units(spec));
    const int steps = quick ? 2 : 60 / (factor * factor * factor) + 2;
    return [w, steps] {
      w->coupling(), w->contacts();  // this thread count's first call (thread buffers, caches)
      const auto t0 = Clock::now();
      for (int s = 0; s < steps; ++s) w->coupling(), w->contacts();
      return double(steps) * double(w->p.size()) / std::chrono::duration<double>(Clock::now() - t0).count();
    };
  };
  struct LatticeScaling { int size; Scaling single, coupled; };
  Scaling sp, sp_large, ct, cl;
  Stats transfer;
  std::vector<LatticeScaling> sl;
  try {
    transfer = cache_line_transfer_ns(aff, reps, quick);
    spdlog::info("bench: core scaling: a cache line passes between CPUs {} and {} in {:.0f} ns (median){}", aff.cpus[0],
                 aff.cpus[1], transfer.median,
                 transfer.median > kSlowTransferNs ? ": slowly, as between cores that share no cache" : "");
    ct = measure(aff, threads, reps, compute_rate(false, quick));
    cl = measure(aff, threads, reps, compute_rate(true, quick));
    spdlog::info("bench: core scaling: arithmetic {:.2f}x the mean core bound by throughput, {:.2f}x bound by "
                 "latency (medians){}",
                 ct.speedup_over_mean_core.median, cl.speedup_over_mean_core.median,
                 // two cores of their own give both about T x; hardware threads of one core measured
                 // 1.33-1.56x against 1.95-1.96x (c8c417f's probe), two cores 2.5-2.6x against 1.99x
                 ct.speedup_over_mean_core.median < 0.75 * cl.speedup_over_mean_core.median
                     ? ": the CPUs share one core's arithmetic units (hardware threads of one core)"
                     : "");
    sp = measure(aff, threads, reps, particle_rate(1));
    if (!quick) {
      spdlog::info("bench: core scaling: particles, box x2 per side");
      sp_large = measure(aff, threads, reps, particle_rate(2));
    }
    // lattice: single phase and the coupled step (phi_c, previous phi_c, force field), MLUPS
    for (int size : lattice_sizes) {
      spdlog::info("bench: core scaling: lattice {}^3", size);
      LatticeGrid g{size, size, size};
      Lattice lat(g, 0.55, 0.1875);
      const auto n = g.n();
      const CoupledFields fields(n);
      const LatticeSources coupled = fields.sources(), none;
      const int lsteps = quick ? 2 : size >= 192 ? 4 : 6;  // even: both AA step kinds alike
      auto lattice = [&](const LatticeSources& src) {
        return [&, src] {
          lat.step(src, false);  // as the scene steps between samples: no rho, u fields
          lat.step(src, false);
          const auto t0 = Clock::now();
          for (int s = 0; s < lsteps; ++s) lat.step(src, false);
          return double(lsteps) * double(n) / std::chrono::duration<double>(Clock::now() - t0).count() * 1e-6;
        };
      };
      sl.push_back({size, measure(aff, threads, reps, lattice(none)), measure(aff, threads, reps, lattice(coupled))});
    }
  } catch (const std::runtime_error& e) {
    aff.release();
    spdlog::warn("bench: core scaling left out: {}", e.what());
    return "\"core_scaling\": null";
  }
  std::string lattice_json;
  for (const auto& l : sl) {
    spdlog::info("bench: core scaling: lattice {}^3 {:.2f}x the mean core single phase, {:.2f}x coupled (medians)", l.size,
                 l.single.speedup_over_mean_core.median, l.coupled.speedup_over_mean_core.median);
    lattice_json += fmt::format("{}\n     {{\"cells_per_side\": {}, \"single_phase\": {},\n      \"coupled\": {}}}",
                                lattice_json.empty() ? "" : ",", l.size, scaling_json(aff, l.single, "mlups"),
                                scaling_json(aff, l.coupled, "mlups"));
  }
  // the base-case box passes stencils between the threads every step: its speedup is read against
  // this run's transfer time, not a number measured elsewhere
  spdlog::info("bench: core scaling: particles {:.2f}x the mean core (efficiency {:.2f}), median, with a cache line "
               "passing between the cores in {:.0f} ns",
               sp.speedup_over_mean_core.median, sp.efficiency.median, transfer.median);
  std::string large = "null";
  if (!quick) {
    spdlog::info("bench: core scaling: particles, box x2: {:.2f}x the mean core (efficiency {:.2f}), median",
                 sp_large.speedup_over_mean_core.median, sp_large.efficiency.median);
    large = scaling_json(aff, sp_large, "updates_per_s");
  }
  return fmt::format("\"core_scaling\": {{\"threads\": {},\n    \"cache_line_transfer_ns\": {},\n    \"compute\": {{\"throughput_bound\": {},\n"
                     "      \"latency_bound\": {}}},\n    \"particles\": {},\n    \"particles_box_x2\": {},\n    "
                     "\"lattice\": [{}]}}",
                     threads, json(transfer), scaling_json(aff, ct, "ops_per_s"), scaling_json(aff, cl, "ops_per_s"),
                     scaling_json(aff, sp, "updates_per_s"), large, lattice_json);
}

std::string work_split_json(int threads, int reps, bool quick) {
  const RunSpec spec = parse_run_spec("scene: periodic_settling\n", {}, "bench");
  const LatticeUnits lu = derive_lattice_units(spec);
  omp_set_num_threads(threads);
  PeriodicSettling scene(spec, lu);
  scene.initialise();
  const int block = quick ? 20 : 200;
  for (int s = 0; s < block; ++s) scene.step_as_scheduled();  // leave the start
  WorkSplit& split = WorkSplit::instance();
  WorkSplit* const splits[] = {&split, &WorkSplit::lattice()};  // the particles' and the lattice's alike
  std::vector<double> equal_cum(threads + 1);
  for (int t = 0; t <= threads; ++t) equal_cum[t] = double(t) / threads;
  std::vector<double> adapting, equal, ratio, share0;
  for (int r = 0; r < reps; ++r) {
    double sec[2];
    for (int frozen = 0; frozen < 2; ++frozen) {  // adapting first, then equal shares
      for (WorkSplit* w : splits) w->set_shares(frozen ? equal_cum : std::vector<double>{}, frozen == 1);
      double sum0 = 0;
      const auto t0 = Clock::now();
      for (int s = 0; s < block; ++s) scene.step_as_scheduled(), sum0 += split.share(0);
      sec[frozen] = std::chrono::duration<double>(Clock::now() - t0).count() / block;
      if (!frozen) share0.push_back(sum0 / block);
    }
    adapting.push_back(sec[0]), equal.push_back(sec[1]), ratio.push_back(sec[0] / sec[1]);
  }
  for (WorkSplit* w : splits) w->set_shares({}, false);  // adapt() starts equal again
  spdlog::info("bench: work split: adapting / equal shares {:.3f} (median of {} block pairs)", stats(ratio).median, reps);
  return fmt::format("\"work_split\": {{\"threads\": {}, \"block_steps\": {}, \"seconds_per_step_adapting\": {}, "
                     "\"seconds_per_step_equal\": {}, \"adapting_over_equal\": {}, \"thread0_share_adapting\": {}}}",
                     threads, block, json(stats(adapting)), json(stats(equal)), json(stats(ratio)), json(stats(share0)));
}

}  // namespace slurry::bench
