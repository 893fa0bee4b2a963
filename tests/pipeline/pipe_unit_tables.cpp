// Tables: formats and the --where filter.
#include <gtest/gtest.h>

#include "queries.hpp"
#include "table.hpp"
#include "util.hpp"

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
