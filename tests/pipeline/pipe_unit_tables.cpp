// Tables: formats and the --where filter.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "queries.hpp"
#include "report_tank.hpp"
#include "table.hpp"
#include "util.hpp"
#include "views.hpp"

using namespace slurry::pipe;

namespace {
Table sample() {
  Table t;
  t.columns = {"run", "status", "numerics.lambda_over_d", "us"};
  t.add({"a1", "done", "1.5", "0.15"});
  t.add({"b2", "not_steady", "inf", "0.153"});
  t.add({"c3", "failed", "1", ""});
  return t;
}
}  // namespace

TEST(Tables, Formats) {
  Table t = sample();
  EXPECT_EQ(t.render("csv").substr(0, 36), "run,status,numerics.lambda_over_d,us");
  std::string j = t.render("json");
  EXPECT_NE(j.find("\"us\": 0.15}"), std::string::npos) << j;
  EXPECT_NE(j.find("\"numerics.lambda_over_d\": \"inf\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"us\": null"), std::string::npos) << j;
  EXPECT_NE(t.render("md").find("|---|---|---|---|"), std::string::npos);
  EXPECT_THROW(t.render("xml"), UsageError);
}

TEST(Tables, WhereFilter) {
  Table t = sample();
  EXPECT_EQ(filter_rows(t, "status=done").rows.size(), 1u);
  EXPECT_EQ(filter_rows(t, "numerics.lambda_over_d>=1.5").rows.size(), 2u);  // inf compares as a number
  EXPECT_EQ(filter_rows(t, "numerics.lambda_over_d = inf and status != done").rows.size(), 1u);
  EXPECT_EQ(filter_rows(t, "us<0.152").rows.size(), 1u);
  EXPECT_EQ(filter_rows(t, "").rows.size(), 3u);
  EXPECT_THROW(filter_rows(t, "lambda=1"), UsageError);
  EXPECT_THROW(filter_rows(t, "status ~ done"), UsageError);
}

TEST(Tables, ValueWithErrorHasTheDigitsTheErrorSupports) {
  EXPECT_EQ(value_pm(0.1523, 0.0021), "0.152 ± 0.002");
  EXPECT_EQ(value_pm(0.1523, 0.0012), "0.1523 ± 0.0012");  // a leading 1 keeps a second digit
  EXPECT_EQ(value_pm(0.15281, 0.0), "0.1528 ± 0");           // a constant series
  EXPECT_EQ(value_pm(0.3, 0.0196), "0.30 ± 0.02");
  EXPECT_EQ(value_pm(1234.0, 25.0), "1230 ± 30");
  EXPECT_EQ(value_pm(1.62087e-8, 5e-13), "(1.62087 ± 0.00005)e-8");
  EXPECT_EQ(value_pm(0.1523, NAN), "0.1523");
  EXPECT_EQ(value_pm(NAN, 0.1), "");
  EXPECT_EQ(display_width("0.152 ± 0.002"), 13u);
}

TEST(Tables, ColumnsAreChosenByStableNames) {
  Table t = sample();
  Table s = select_columns(t, "us,run");
  EXPECT_EQ(s.columns, (std::vector<std::string>{"us", "run"}));
  EXPECT_EQ(s.rows[1], (std::vector<std::string>{"0.153", "b2"}));
  try {
    select_columns(t, "run,uss");
    FAIL() << "unknown column accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("'uss' (did you mean 'us'?"), std::string::npos) << e.what();
  }
}

// A tank campaign's tables and report section (report_tank.hpp) from a run directory holding a
// tank's series: the results table leads with the power number, the report's row gives the
// suspended fraction at the series rows nearest 1 and 4 revolutions (the last row, 3.98, stands
// for 4) and '-' past the run's end, and the cost per revolution from the run's record.
TEST(Tables, TankCampaignTablesAndReport) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "tank_report_run";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "series.csv");
    f << "revolutions,step,power_number,kinetic_energy,liquid_mass,max_u_over_tip,suspended_fraction,cloud_height,"
         "mean_height,floor_fraction,max_overlap_d\n";
    for (int i = 1; i <= 80; ++i) f << 0.0497 * i << "," << 40 * i << ",2.3,0.01,1,1.4," << 0.01 * i << ",0.3,0.15,0.02,0.005\n";
  }
  RunView r;
  r.row.id = "0123456789abcdef", r.row.dir = dir.string(), r.row.state = "done";
  r.spec = {{"scene", "stirred_tank"}, {"tank.side_cells", "64"}, {"tank.reynolds", "844"}, {"tank.solids_fraction", "0.138"}};
  StatRow np;
  np.observable = "power_number", np.mean = 2.3, np.err = 0.01, np.window_start = 0.5;
  r.stats["power_number"] = np;
  CostRow c;
  c.wall_s = 398.0, c.core_seconds = 796.0;
  r.cost = c;
  const std::vector<RunView> v{r};
  ASSERT_TRUE(is_tank_run(r));
  const Table full = results_table(v);
  EXPECT_GE(full.col("power_number"), 0);
  EXPECT_LT(full.col("us"), 0);
  EXPECT_NE(results_view(full, v).render("csv").find("Np"), std::string::npos);
  const auto out = std::filesystem::path(::testing::TempDir()) / "tank_report_out";
  std::filesystem::create_directories(out);
  const std::string md = tank_report(v, out);
  // 1 revolution: row 20 (0.994) -> 0.20; 4: the last row (3.976) -> 0.80; 16 and 40: past the end
  EXPECT_NE(md.find("| 0.200 / 0.800 / - / - |"), std::string::npos) << md;
  EXPECT_NE(md.find("2.300 ± 0.010 (from 0.5 rev)"), std::string::npos) << md;  // value_pm: two digits of an error led by 1
  EXPECT_NE(md.find("| 100 | 200 |"), std::string::npos) << md;  // 398 s / 3.976 rev, 796 core-s / 3.976 rev
}
