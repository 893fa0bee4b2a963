// `campaign benchmark export` and `compare` against an exported set: the export reads back entry by
// entry (values, errors, provenance), matches on the physical point only (a resolved us_seen also on
// its filter's lambda_over_d), refuses what it cannot
// write; compare gives one row per run and observable of the set.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include <fmt/format.h>

#include "benchmark_export.hpp"
#include "identity.hpp"
#include "manager.hpp"
#include "pipe_test_util.hpp"
#include "util.hpp"

using namespace slurry::pipe;
using pipetest::fake_run;
using pipetest::FakeStats;
namespace fs = std::filesystem;

namespace {

// Every observable the manager analyses, with values no short decimal holds exactly.
FakeStats all_observables(double scale) {
  FakeStats s;
  double k = 1;
  for (auto& o : observables()) s[o] = {scale * k / 7.0, scale * k / 3000.0}, k += 1;
  return s;
}

ExportOptions opts(const std::string& campaign) {
  ExportOptions o;
  o.name = "test_set";
  o.campaign = campaign;
  o.command = "campaign submit campaigns/" + campaign + ".yaml";
  return o;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(BenchmarkExport, ReadsBackEntryByEntryWithItsProvenance) {
  pipetest::TempDir t("bexport_roundtrip");
  Db db(t.path + "/c.db");
  const std::string a = fake_run(db, "ref", {{"run.seed", "1"}}, all_observables(1.0));
  const std::string b = fake_run(db, "ref", {{"run.seed", "2"}}, all_observables(1.1));
  fake_run(db, "ref", {{"run.seed", "3"}}, all_observables(5.0), 1.0, "failed");
  auto v = load_views(db, "ref");
  BenchmarkSet set = parse_benchmark(export_benchmark(v, opts("ref")), "test_set.yaml");
  EXPECT_EQ(set.name, "test_set");
  EXPECT_EQ(set.kind, "unresolved_simulation");
  EXPECT_TRUE(computed_by_this_project(set)) << set.source;
  ASSERT_EQ(set.entries.size(), 2 * observables().size());  // the failed run is left out
  for (auto& e : set.entries) {
    const RunView* r = e.run == a ? &v[0] : e.run == b ? &v[1] : nullptr;
    ASSERT_NE(r, nullptr) << "unknown run " << e.run;
    const StatRow* s = r->stat(e.observable);
    ASSERT_NE(s, nullptr) << e.observable;
    EXPECT_EQ(e.value, s->mean) << e.observable;  // shortest round-trip text: the same double
    EXPECT_EQ(e.error, s->err) << e.observable;
    EXPECT_EQ(e.n_eff, s->n_eff) << e.observable;
    EXPECT_EQ(e.solver_version, r->row.solver_version);
    EXPECT_EQ(e.command, "campaign submit campaigns/ref.yaml");
    EXPECT_EQ(e.spec, r->row.dir + "/spec.yaml");
    EXPECT_EQ(e.spec_hash, fmt::format("{:016x}", fnv1a64(r->row.canonical)));
    EXPECT_FALSE(e.definition.empty());
    // Only the seed was swept: the entry matches on the physical point alone.
    std::map<std::string, std::string> want;
    for (auto& k : benchmark_match_keys()) want[k] = r->value(k);
    EXPECT_EQ(e.match, want);
  }
}

TEST(BenchmarkExport, ResolvedRunsMatchUnresolvedRunsAtTheSamePhysicalPoint) {
  pipetest::TempDir t("bexport_resolved");
  Db db(t.path + "/c.db");
  fake_run(db, "res", {{"run.seed", "1"}}, all_observables(1.0));
  auto v = load_views(db, "res");
  v[0].spec["physics.coupling"] = "resolved";  // the key the resolved mode brings (schema not needed here)
  BenchmarkSet set = parse_benchmark(export_benchmark(v, opts("res")), "test_set.yaml");
  EXPECT_EQ(set.kind, "resolved_simulation");
  // Every observable matches unresolved runs of any numerics at the same point, except us_seen: the
  // resolved liquid seen through the kernel of the run's lambda_over_d (1.5, the default) matches
  // only unresolved runs of that lambda_over_d.
  FlatSpec same_lambda = resolve({{"numerics.d_over_dx", "2"}, {"numerics.lambda_over_d", "1.5"}});
  EXPECT_EQ(references_for(set, same_lambda).size(), observables().size());
  FlatSpec other_lambda = resolve({{"numerics.d_over_dx", "2"}, {"numerics.lambda_over_d", "3"}});
  const auto refs = references_for(set, other_lambda);
  EXPECT_EQ(refs.size(), observables().size() - 1);
  for (auto& r : refs) EXPECT_NE(r.observable, "us_seen");
  FlatSpec other_phi = resolve({{"suspension.solids_fraction", "0.3"}});
  EXPECT_TRUE(references_for(set, other_phi).empty());
  // Mixed kinds are refused, naming the campaign and the way out.
  fake_run(db, "res", {{"run.seed", "2"}}, all_observables(1.0));
  auto mixed = load_views(db, "res");
  mixed[0].spec["physics.coupling"] = "resolved";
  std::string m = message_of([&] { export_benchmark(mixed, opts("res")); });
  EXPECT_NE(m.find("campaign 'res' mixes 1 resolved and 1 unresolved"), std::string::npos) << m;
}

TEST(BenchmarkExport, UnresolvedSetsAlsoMatchTheSweptNumerics) {
  pipetest::TempDir t("bexport_unresolved");
  Db db(t.path + "/c.db");
  fake_run(db, "u", {{"numerics.lambda_over_d", "1.5"}, {"run.seed", "1"}}, all_observables(1.0));
  fake_run(db, "u", {{"numerics.lambda_over_d", "3"}, {"run.seed", "1"}}, all_observables(2.0));
  BenchmarkSet set = parse_benchmark(export_benchmark(load_views(db, "u"), opts("u")), "test_set.yaml");
  auto refs = references_for(set, resolve({{"numerics.lambda_over_d", "3"}}));
  ASSERT_EQ(refs.size(), observables().size());
  EXPECT_EQ(refs[0].value, all_observables(2.0).at(refs[0].observable).first);
  EXPECT_EQ(set.entries[0].match.count("run.seed"), 0u);
}

TEST(BenchmarkExport, RefusesWhatItCannotWrite) {
  pipetest::TempDir t("bexport_refusals");
  Db db(t.path + "/c.db");
  fake_run(db, "f", {{"run.seed", "1"}}, all_observables(1.0), 1.0, "failed");
  std::string m = message_of([&] { export_benchmark(load_views(db, "f"), opts("f")); });
  EXPECT_NE(m.find("campaign 'f' has no finished run"), std::string::npos) << m;
  EXPECT_NE(m.find("1 failed"), std::string::npos) << "the states are named: " << m;
  ExportOptions bad = opts("f");
  bad.name = "my set";
  m = message_of([&] { export_benchmark(load_views(db, "f"), bad); });
  EXPECT_NE(m.find("--name 'my set'"), std::string::npos) << m;

  fake_run(db, "ok", {{"run.seed", "11"}}, all_observables(1.0));  // run ids are global: another seed
  const std::string yaml = export_benchmark(load_views(db, "ok"), opts("ok"));
  const std::string dir = t.path + "/bench";
  const std::string path = write_benchmark(dir, "test_set", yaml, false);
  EXPECT_EQ(load_benchmarks(dir).size(), 1u);
  m = message_of([&] { write_benchmark(dir, "test_set", yaml, false); });
  EXPECT_NE(m.find("exists: pass --force"), std::string::npos) << m;
  pipetest::write(path, "name: test_set\n");  // --force writes over it
  EXPECT_EQ(write_benchmark(dir, "test_set", yaml, true), path);
  EXPECT_EQ(read_file(path), yaml);
  // Another file giving its set the same name would make --benchmark ambiguous.
  pipetest::write(dir + "/alias.yaml", "name: taken\n");
  m = message_of([&] { write_benchmark(dir, "taken", yaml, false); });
  EXPECT_NE(m.find("'taken' already exists in " + dir + "/alias.yaml"), std::string::npos) << m;
  // Unknown keys of an entry are refused like those of the set.
  EXPECT_THROW(parse_benchmark("name: x\nentries:\n  - {value: 1, n_ef: 3}\n", "x.yaml"), SpecError);
  EXPECT_THROW(parse_benchmark("name: x\nentries:\n  - {error: 1}\n", "x.yaml"), SpecError);
}

TEST(BenchmarkExport, CommandLineWritesOnceAndRefusesOverwrite) {
  pipetest::TempDir t("bexport_cli");
  const std::string db_path = t.path + "/c.db";
  {
    Db db(db_path);
    fake_run(db, "cli", {{"run.seed", "1"}}, all_observables(1.0));
    fake_run(db, "cli", {{"run.seed", "2"}}, all_observables(1.0), 1.0, "failed");
  }
  auto campaign = [&](const std::string& args) {
    return pipetest::sh(fmt::format("cd {} && {} --db {} {} 2>>err.log", t.path, CAMPAIGN_EXE, db_path, args));
  };
  EXPECT_EQ(campaign("benchmark export cli --name cli_set --out out"), kOk);
  ASSERT_TRUE(fs::exists(t.path + "/out/cli_set.yaml"));
  EXPECT_EQ(parse_benchmark(read_file(t.path + "/out/cli_set.yaml"), "x").entries.size(), observables().size());
  EXPECT_EQ(campaign("benchmark export cli --name cli_set --out out"), kUsage);
  EXPECT_EQ(campaign("benchmark export cli --name cli_set --out out --force"), kOk);
  EXPECT_EQ(campaign("benchmark export cli --name other --out out --where status=failed"), kUsage);
  EXPECT_NE(read_file(t.path + "/err.log").find("campaign 'cli' has no finished run"), std::string::npos);
  EXPECT_FALSE(fs::exists(t.path + "/out/other.yaml"));
}

TEST(Compare, OneRowPerRunAndObservableOfTheSet) {
  pipetest::TempDir t("compare_all_obs");
  Db db(t.path + "/c.db");
  // the resolved run's us_seen is filtered with lambda/d 2: it is compared with the lambda/d 2 run only
  fake_run(db, "ref", {{"run.seed", "5"}, {"numerics.lambda_over_d", "2"}}, all_observables(1.0));
  auto ref_views = load_views(db, "ref");
  ref_views[0].spec["physics.coupling"] = "resolved";
  BenchmarkSet set = parse_benchmark(export_benchmark(ref_views, opts("ref")), "test_set.yaml");
  FakeStats few = all_observables(1.2);  // 20% above the reference, every observable
  few.erase("upz");                      // a run without one observable still gets its row
  fake_run(db, "u", {{"numerics.lambda_over_d", "2"}}, few);
  fake_run(db, "u", {{"numerics.lambda_over_d", "3"}}, all_observables(0.9));
  Table c = compare_table(load_views(db, "u"), {set}, "test_set");
  ASSERT_EQ(c.rows.size(), 2 * observables().size() - 1);
  for (auto& r : c.rows)
    EXPECT_FALSE(r[c.col("observable")] == "us_seen" && r[c.col("numerics.lambda_over_d")] == "3");
  const FakeStats ref = all_observables(1.0);
  for (auto& r : c.rows) {
    const std::string obs = r[c.col("observable")], lam = r[c.col("numerics.lambda_over_d")];
    EXPECT_EQ(r[c.col("ref_run")], ref_views[0].row.id);
    EXPECT_EQ(std::stod(r[c.col("reference")]), std::stod(fmt_num(ref.at(obs).first, 4))) << obs;
    if (lam == "2" && obs == "upz") {
      EXPECT_EQ(r[c.col("value")], "") << "no value for an observable the run lacks";
      continue;
    }
    const double scale = lam == "2" ? 1.2 : 0.9;
    EXPECT_NEAR(std::stod(r[c.col("deviation_pct")]), 100 * (scale - 1), 0.01) << obs << " at lambda " << lam;
    // z: the deviation over the combined standard error sqrt(err^2 + ref_err^2).
    const double e = ref.at(obs).second, z = (scale - 1) * ref.at(obs).first / std::hypot(scale * e, e);
    EXPECT_NEAR(std::stod(r[c.col("z")]), z, 0.01 + 1e-3 * std::abs(z)) << obs;
  }
}

// A run that ended not steady is left out unless asked for (the refusal says how); with
// --include-not-steady its entries read back with the statistics' flags, and a done run's have none.
TEST(BenchmarkExport, NotSteadyRunsOnlyWhenAskedAndFlagged) {
  pipetest::TempDir t("bexport_not_steady");
  Db db(t.path + "/c.db");
  const std::string a = fake_run(db, "ns", {{"run.seed", "1"}}, all_observables(1.0), 1.0, "not_steady");
  auto v = load_views(db, "ns");
  const std::string m = message_of([&] { export_benchmark(v, opts("ns")); });
  EXPECT_NE(m.find("--include-not-steady"), std::string::npos) << m;
  const std::string b = fake_run(db, "ns", {{"run.seed", "2"}}, all_observables(1.1));
  v = load_views(db, "ns");
  ExportOptions o = opts("ns");
  o.include_not_steady = true;
  BenchmarkSet set = parse_benchmark(export_benchmark(v, o), "test_set.yaml");
  ASSERT_EQ(set.entries.size(), 2 * observables().size());
  for (auto& e : set.entries) EXPECT_EQ(e.flags, e.run == a ? "not_steady,short_window" : "") << e.run << " " << e.observable;
  EXPECT_EQ(parse_benchmark(export_benchmark(v, opts("ns")), "x.yaml").entries.size(), observables().size());
}

// A campaign of the stirred tank is refused: a set holds the box's observables and matches on suspension.*.
TEST(BenchmarkExport, RefusesTankRuns) {
  pipetest::TempDir t("bexport_tank");
  Db db(t.path + "/c.db");
  fake_run(db, "tank", {{"scene", "stirred_tank"}}, {{"power_number", {2.3, 0.01}}});
  const std::string m = message_of([&] { export_benchmark(load_views(db, "tank"), opts("tank")); });
  EXPECT_NE(m.find("stirred-tank"), std::string::npos) << m;
}
