#include <gtest/gtest.h>

#include "sqlite_peek.h"
#include "store/migrations.h"
#include "store/sqlite_connection.h"
#include "store_test_util.h"

namespace affmap::store {
namespace {

using test::Peek;
using test::StoreTest;

TEST_F(StoreTest, MigratesAnEmptyFileToTheLatestVersion) {
  const int latest = internal::AllMigrations().back().version;
  EXPECT_EQ(latest, 1);
  EXPECT_EQ(store_->SchemaVersion(), latest);
  Peek peek(DbPath());
  EXPECT_EQ(peek.Int("PRAGMA user_version"), latest);
  EXPECT_EQ(peek.Text("PRAGMA journal_mode"), "wal");
  for (const char* table :
       {"maps", "scans", "segments", "labels", "objects", "octrees", "models", "jobs"}) {
    EXPECT_EQ(
        peek.Int(std::string("SELECT COUNT(*) FROM sqlite_schema WHERE name = '") + table + "'"), 1)
        << table;
  }
}

TEST_F(StoreTest, ReopenKeepsVersionAndData) {
  ASSERT_TRUE(store_->EnsureMap({"lab", 0.02, 3.0, ""}).ok());
  Reopen();
  EXPECT_EQ(store_->SchemaVersion(), 1);
  Result<MapRecord> map = store_->GetMap("lab");
  ASSERT_TRUE(map.ok()) << map.status().ToString();
  EXPECT_DOUBLE_EQ(map->resolution_m, 0.02);
  EXPECT_EQ(Peek(DbPath()).Int("PRAGMA user_version"), 1);
}

TEST_F(StoreTest, RefusesANewerSchemaVersion) {
  store_.reset();
  Peek(DbPath()).Exec("PRAGMA user_version = 99");
  StoreConfig config;
  config.path = DbPath();
  Result<std::unique_ptr<Store>> opened = Store::Open(config);
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.status().code(), ErrorCode::kConflict);
  EXPECT_NE(opened.status().message().find("99"), std::string::npos) << opened.status().message();
}

TEST_F(StoreTest, IntegrityCheckSaysOk) {
  test::InsertSample(*store_, "lab", 3);
  Result<std::string> report = store_->IntegrityCheck();
  ASSERT_TRUE(report.ok()) << report.status().ToString();
  EXPECT_EQ(report.value(), "ok");
  EXPECT_TRUE(store_->Checkpoint().ok());
}

TEST(MigrationTest, AppliesLaterMigrationsInOrderAndOnlyOnce) {
  test::TempDir dir;
  const std::string path = (dir.path() / "m.db").string();
  const internal::Migration v1[] = {{1, "CREATE TABLE a (x INTEGER)"}};
  const internal::Migration v2[] = {{1, "CREATE TABLE a (x INTEGER)"},
                                    {2,
                                     "ALTER TABLE a ADD COLUMN y TEXT; "
                                     "INSERT INTO a (x, y) VALUES (1, 'two')"}};
  {
    auto c = internal::Connection::Open(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, 1000);
    ASSERT_TRUE(c.ok()) << c.status().ToString();
    Result<int> version = internal::Migrate(**c, v1);
    ASSERT_TRUE(version.ok()) << version.status().ToString();
    EXPECT_EQ(version.value(), 1);
    version = internal::Migrate(**c, v2);
    ASSERT_TRUE(version.ok()) << version.status().ToString();
    EXPECT_EQ(version.value(), 2);
    version = internal::Migrate(**c, v2);  // nothing left to do
    ASSERT_TRUE(version.ok()) << version.status().ToString();
  }
  Peek peek(path);
  EXPECT_EQ(peek.Int("PRAGMA user_version"), 2);
  EXPECT_EQ(peek.Int("SELECT COUNT(*) FROM a"), 1);  // migration 2 ran exactly once
  EXPECT_EQ(peek.Text("SELECT y FROM a"), "two");
}

TEST(MigrationTest, AFailingMigrationLeavesThePreviousVersion) {
  test::TempDir dir;
  const std::string path = (dir.path() / "m.db").string();
  const internal::Migration broken[] = {
      {1, "CREATE TABLE a (x INTEGER)"},
      {2, "CREATE TABLE b (x INTEGER); INSERT INTO no_such_table VALUES (1)"}};
  {
    auto c = internal::Connection::Open(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, 1000);
    ASSERT_TRUE(c.ok());
    Result<int> version = internal::Migrate(**c, broken);
    ASSERT_FALSE(version.ok());
    EXPECT_NE(version.status().message().find("migration 2"), std::string::npos);
  }
  Peek peek(path);
  EXPECT_EQ(peek.Int("PRAGMA user_version"), 1);
  EXPECT_EQ(peek.Int("SELECT COUNT(*) FROM sqlite_schema WHERE name = 'b'"), 0);
}

}  // namespace
}  // namespace affmap::store
