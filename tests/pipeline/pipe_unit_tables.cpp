// Tables: formats and the --where filter.
#include <gtest/gtest.h>

#include "queries.hpp"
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
