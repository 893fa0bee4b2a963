// slurry: volume-averaged lattice-Boltzmann / point-particle simulator (command-line entry).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "bench.hpp"
#include "io/run_driver.hpp"
#include "io/spec.hpp"
#include "scenes/lattice_units.hpp"
#include "scenes/tank_scene.hpp"

int main(int argc, char** argv) {
  auto logger = spdlog::stderr_color_mt("slurry");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[slurry] %^%l%$: %v");

  CLI::App app{"slurry " SLURRY_VERSION ": dense solid-liquid suspensions, lattice Boltzmann + point particles"};
  app.set_version_flag("--version", std::string("slurry ") + SLURRY_VERSION);
  app.require_subcommand(1);
  std::string spec_path, out_dir, dir;
  std::vector<std::string> sets;
  bool csv = false;

  auto* run = app.add_subcommand("run", "Run a spec into a new run directory");
  run->add_option("spec", spec_path, "Run spec (YAML)")->required();
  run->add_option("--out", out_dir, "Run directory to create")->required();
  run->add_option("--set", sets, "Override a spec key: key.path=value (repeatable)");

  auto* resume = app.add_subcommand("resume", "Continue a run from its newest valid restart file");
  resume->add_option("dir", dir, "Run directory")->required();
  resume->add_option("--set", sets, "Extend or retune: run.duration=T, run.threads=N, ...");

  auto* info = app.add_subcommand("info", "Print the derived lattice parameters as JSON, without running");
  info->add_option("spec", spec_path, "Run spec (YAML)")->required();
  info->add_option("--set", sets, "Override a spec key: key.path=value (repeatable)");

  auto* series = app.add_subcommand("series", "Print a run's time series");
  series->add_option("dir", dir, "Run directory")->required();
  series->add_flag("--csv", csv, "CSV output (the default and only format for now)");

  slurry::bench::Options bopt;
  bool bench_json = false;
  auto* bench = app.add_subcommand("bench", "Measure lattice (vs a same-run memory roofline), particle and base-case speed");
  bench->add_flag("--json", bench_json, "Print the results as JSON (the only format)");
  bench->add_option("--threads", bopt.threads, "Thread counts to measure (default 1 2)");
  bench->add_option("--sizes", bopt.sizes, "Lattice sizes, cells per side (default 64 128 192)");
  bench->add_option("--repetitions", bopt.repetitions, "Samples per measurement (min/median/max reported)");
  bench->add_flag("--scaling", bopt.scaling, "Also the scaling table: time per step against cells, particles and lambda/d, against the cost model");
  bench->add_option("--lbm-ref", bopt.lbm_ref, "Path of a built lbm_ref (../shared/tools/lbmperf): its aa and aa_ext kernels run at each size, beside ours")
      ->check(CLI::ExistingFile);
  bench->add_option("--stream19", bopt.stream19, "Path of a built stream19 (../shared/tools/lbmperf): its update-19 runs beside the roofline probe")
      ->check(CLI::ExistingFile);
  bench->add_flag("--lattice-only", bopt.lattice_only, "Only the lattice: the roofline probe, stream19's update-19, the sizes, --lbm-ref, the row kernels' A/B (about 25 s; 45 s with --stream19 and --lbm-ref)");
  bench->add_flag("--quick", bopt.quick, "Tiny sizes and few steps (a smoke test, not a measurement)");
  auto* keys = app.add_subcommand("keys", "List every run-spec key: type, default, allowed range, unit, meaning");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : slurry::kUsage;
  }

  if (*keys) {
    fmt::print("{}", slurry::schema_markdown());
    return 0;
  }
  if (*bench) {
    fmt::print("{}", slurry::bench::run(bopt));
    return 0;
  }
  if (*run) return slurry::run_new(spec_path, out_dir, sets);
  if (*resume) return slurry::run_resume(dir, sets);
  if (*info) {
    try {
      auto spec = slurry::load_run_spec(spec_path, sets);
      if (spec.scene == "stirred_tank") {
        fmt::print("{}\n", slurry::tank_units_json(spec, slurry::derive_tank_units(spec)));
        return 0;
      }
      auto lu = slurry::derive_lattice_units(spec);
      fmt::print("{}\n", slurry::lattice_units_json(spec, lu));
      return 0;
    } catch (const slurry::SpecError& e) {
      fmt::print(stderr, "slurry: bad spec: {}\n", e.what());
      return slurry::kBadSpec;
    }
  }
  if (*series) {
    std::ifstream in(dir + "/series.csv");
    if (!in) {
      fmt::print(stderr, "slurry: {}/series.csv: cannot open\n", dir);
      return slurry::kIoError;
    }
    std::cout << in.rdbuf();
    return 0;
  }
  return slurry::kUsage;
}
