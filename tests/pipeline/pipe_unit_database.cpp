// Database: migrations, exclusive leases, orphan detection.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "database.hpp"
#include "pipe_test_util.hpp"
#include "util.hpp"

using namespace slurry::pipe;

namespace {
RunRow row(const std::string& id) {
  RunRow r;
  r.id = id;
  r.campaign = "c";
  r.spec = "{}";
  r.canonical = "";
  r.params = "{}";
  r.solver_version = "v";
  r.dir = "/nonexistent/" + id;
  return r;
}
}  // namespace

TEST(Database, MigratesToTheLatestVersionOnce) {
  pipetest::TempDir t("db_migrate");
  std::string p = t.path + "/c.db";
  {
    Db db(p);
    EXPECT_EQ(db.schema_version(), Db::latest_schema_version());
    EXPECT_GE(Db::latest_schema_version(), 2);
  }
  Db db(p);  // reopening does not re-apply
  EXPECT_EQ(db.query("SELECT count(*) FROM schema_version")[0][0], DbValue(static_cast<long long>(Db::latest_schema_version())));
  EXPECT_EQ(db.query("PRAGMA journal_mode")[0][0], DbValue(std::string("wal")));
}

TEST(Database, ClaimIsExclusiveAcrossConnections) {
  pipetest::TempDir t("db_claim");
  Db a(t.path + "/c.db"), b(t.path + "/c.db");
  a.upsert_campaign("c", "x.yaml", "name: c", t.path);
  EXPECT_TRUE(a.insert_run(row("r1")));
  EXPECT_FALSE(b.insert_run(row("r1")));  // same id: never a second record
  EXPECT_TRUE(a.claim("r1", {"pending"}, 111, hostname()));
  EXPECT_FALSE(b.claim("r1", {"pending", "interrupted"}, 222, hostname()));
  auto r = b.run("r1");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->state, "running");
  EXPECT_EQ(r->lease_pid, 111);
}

TEST(Database, OrphanedLeaseOfADeadManagerBecomesInterrupted) {
  pipetest::TempDir t("db_orphan");
  Db db(t.path + "/c.db");
  db.upsert_campaign("c", "x.yaml", "name: c", t.path);
  db.insert_run(row("dead"));
  db.insert_run(row("alive"));
  pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // a pid that no longer exists
  ASSERT_TRUE(db.claim("dead", {"pending"}, child, hostname()));
  ASSERT_TRUE(db.claim("alive", {"pending"}, getpid(), hostname()));
  AttemptRow a;
  a.run_id = "dead";
  a.command = "run";
  a.argv = "slurry run";
  a.start_time = now_unix();
  a.host = hostname();
  a.manager_pid = child;
  db.start_attempt(a);
  auto rec = db.recover_orphans();
  ASSERT_EQ(rec.size(), 1u);
  EXPECT_EQ(rec[0], "dead");
  EXPECT_EQ(db.run("dead")->state, "interrupted");
  EXPECT_EQ(db.run("alive")->state, "running");
  auto at = db.attempts("dead");
  ASSERT_EQ(at.size(), 1u);
  EXPECT_TRUE(at[0].end_time.has_value());
  EXPECT_EQ(at[0].outcome, "interrupted");
  // A stale lease from another host is reclaimed only after the stale time.
  db.insert_run(row("remote"));
  ASSERT_TRUE(db.claim("remote", {"pending"}, 1, "otherhost"));
  EXPECT_TRUE(db.recover_orphans(120).empty());
  db.exec("UPDATE runs SET lease_time = lease_time - 1000 WHERE id='remote'");
  EXPECT_EQ(db.recover_orphans(120).size(), 1u);
}

TEST(Database, BusyDatabaseReportsDbBusy) {
  pipetest::TempDir t("db_busy");
  Db a(t.path + "/c.db"), b(t.path + "/c.db", 100);
  a.exec("BEGIN IMMEDIATE");
  EXPECT_THROW(b.transaction([&] { b.exec("INSERT INTO schema_version VALUES (99, 'x')"); }), DbBusy);
  a.exec("ROLLBACK");
}
