// schemas/config.schema.json: a full config, the empty one, and one broken field at a time.
#include "schema_test_util.h"

namespace affmap::schema_test {
namespace {

const char kConfig[] = "config.schema.json";

json FullConfig() {
  return json::parse(R"({
    "listen": "0.0.0.0:8080",
    "data_dir": "/var/lib/affmap",
    "plugin_dirs": ["/usr/lib/affmap/plugins", "./plugins"],
    "model": "embedded",
    "tokens": [
      {"token": "0123456789abcdef0123", "role": "admin", "name": "ops"},
      {"token": "robot-token-000000001", "role": "write"}
    ],
    "limits": {"max_body_bytes": 67108864, "max_points_per_scan": 2000000,
               "max_header_bytes": 16384, "request_timeout_s": 30.5, "upload_workers": 2,
               "upload_queue": 8, "http_threads": 16},
    "map": {"resolution_m": 0.05, "max_range_m": 5},
    "entropy_form": "bernoulli",
    "merge": {"proximity_m": 0.1, "similarity": 0.25},
    "pipeline": {"segmentation": {"method": "region_growing"}, "anything": [1, 2]},
    "log_level": "info"
  })");
}

/// FullConfig with the value at `pointer` replaced.
json With(const std::string& pointer, const json& value) {
  json config = FullConfig();
  config[json::json_pointer(pointer)] = value;
  return config;
}

TEST(ConfigSchema, FullAndEmptyConfigsPass) {
  EXPECT_TRUE(Passes(Check(kConfig, FullConfig())));
  EXPECT_TRUE(Passes(Check(kConfig, json::object())));
  EXPECT_TRUE(Passes(Check(kConfig, {{"listen", "[::1]:9000"}, {"model", "/srv/m.json"}})));
  EXPECT_TRUE(Passes(Check(kConfig, {{"limits", {{"http_threads", 2}}}})));
}

TEST(ConfigSchema, TopLevelMustBeAnObjectWithKnownFields) {
  EXPECT_TRUE(FailsWith(Check(kConfig, json::array()), "(root): expected object, got array"));
  EXPECT_TRUE(FailsWith(Check(kConfig, {{"port", 8080}}), "(root): unknown field 'port'"));
}

TEST(ConfigSchema, Tokens) {
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/tokens/0/role", "root")),
                        "tokens[0].role: must be one of read, write, admin"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/tokens/1/token", "short")),
                        "tokens[1].token: must be at least 16 characters long, got 5"));
  json no_role = FullConfig();
  no_role["tokens"][0].erase("role");
  EXPECT_TRUE(FailsWith(Check(kConfig, no_role), "tokens[0]: missing required field 'role'"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/tokens/0/roles", "admin")),
                        "tokens[0]: unknown field 'roles'"));
  EXPECT_TRUE(
      FailsWith(Check(kConfig, With("/tokens", "abc")), "tokens: expected array, got string"));
}

TEST(ConfigSchema, Limits) {
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/limits/max_bodybytes", 5)),
                        "limits: unknown field 'max_bodybytes'"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/limits/max_body_bytes", 1.5)),
                        "limits.max_body_bytes: expected integer, got number"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/limits/upload_workers", 0)),
                        "limits.upload_workers: must be >= 1, got 0"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/limits/upload_workers", 17)),
                        "limits.upload_workers: must be <= 16, got 17"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/limits/upload_queue", 1025)),
                        "limits.upload_queue: must be <= 1024"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/limits/http_threads", 1)),
                        "limits.http_threads: must be >= 2, got 1"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/limits/http_threads", 257)),
                        "limits.http_threads: must be <= 256"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/limits/request_timeout_s", 0)),
                        "limits.request_timeout_s: must be > 0, got 0"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/limits/max_points_per_scan", "many")),
                        "limits.max_points_per_scan: expected integer, got string"));
}

TEST(ConfigSchema, MapMergeAndEnums) {
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/map/resolution_m", 0.001)),
                        "map.resolution_m: must be >= 0.01, got 0.001"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/map/max_range_m", 200)),
                        "map.max_range_m: must be <= 100, got 200"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/map/voxel_m", 1)), "map: unknown field 'voxel_m'"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/merge/proximity_m", 0)),
                        "merge.proximity_m: must be > 0, got 0"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/merge/similarity", -0.5)),
                        "merge.similarity: must be >= 0, got -0.5"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/entropy_form", "shannon")),
                        "entropy_form: must be one of bernoulli, paper"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/log_level", "trace")),
                        "log_level: must be one of debug, info, warn, error"));
  EXPECT_TRUE(
      FailsWith(Check(kConfig, With("/pipeline", 5)), "pipeline: expected object, got integer"));
}

TEST(ConfigSchema, PathsAndListen) {
  EXPECT_TRUE(
      FailsWith(Check(kConfig, With("/listen", "localhost")), "listen: does not match pattern"));
  EXPECT_TRUE(
      FailsWith(Check(kConfig, With("/listen", "host:port")), "listen: does not match pattern"));
  EXPECT_TRUE(Passes(Check(kConfig, With("/listen", "127.0.0.1:18080"))));
  EXPECT_TRUE(Passes(Check(kConfig, With("/listen", "affmap.local:80"))));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/plugin_dirs/1", 3)),
                        "plugin_dirs[1]: expected string, got integer"));
  EXPECT_TRUE(FailsWith(Check(kConfig, With("/data_dir", "")),
                        "data_dir: must be at least 1 characters long"));
  EXPECT_TRUE(
      FailsWith(Check(kConfig, With("/model", false)), "model: expected string, got boolean"));
}

}  // namespace
}  // namespace affmap::schema_test
