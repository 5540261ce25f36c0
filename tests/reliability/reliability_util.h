// Shared checks of the reliability suite: generated scans that differ from each other, the
// "answered 201" record of an upload, the whole-scan and no-half-written-scan checks over HTTP,
// and SQLite's integrity_check on a stopped server's database.
#pragma once

#include <gtest/gtest.h>
#include <httplib.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>

#include "test_clouds.h"

namespace affmap::rtest {

using nlohmann::json;

/// A small box scene; index moves the box (and every third scan is 96 x 72 instead of 80 x 60)
/// so that consecutive uploads differ in content and size.
itest::BoxScene VariedScene(int index);
/// One upload that was answered 201: what it said, and the image size it was sent with.
struct AckedScan {
  std::string map;
  int64_t id = 0;
  int64_t num_points = 0;
  int64_t num_segments = 0;
  int width_px = 0;
  int height_px = 0;
};
/// The AckedScan of a 201 body (id, num_points, num_segments) for a scene sent to map.
AckedScan AckFromBody(const json& body, const std::string& map, const itest::BoxScene& scene);

/// GET path as JSON with status 200, else a discarded value and the problem in *error.
json GetJson(httplib::Client& client, const std::string& path, std::string* error);
/// Every segment id that GET /v1/maps/{map}/segments?scan=ID lists (paged); *total gets the
/// answer's total. False (and *error) when a page did not answer 200.
bool ScanSegmentIds(httplib::Client& client, const std::string& map, int64_t scan_id,
                    std::set<int64_t>* ids, int64_t* total, std::string* error);
/// The segment ids in the scan's segmentation (without -1); *entries gets the array length.
bool SegmentationIds(httplib::Client& client, const std::string& map, int64_t scan_id,
                     std::set<int64_t>* ids, size_t* entries, std::string* error);

/// The scan is present and whole: GET scan answers num_points and num_segments as at upload,
/// its segmentation has width * height entries, and the set of segment ids in it (without -1)
/// is exactly the set GET segments?scan=ID lists, num_segments of them.
::testing::AssertionResult ScanIsWhole(httplib::Client& client, const AckedScan& scan);
/// Every scan that GET /v1/maps/{map}/scans lists is consistent: its num_segments equals the
/// segments list's total for it and its segmentation's ids equal that list. *checked counts
/// the scans looked at.
::testing::AssertionResult MapHasNoHalfWrittenScan(httplib::Client& client, const std::string& map,
                                                   size_t* checked);
/// MapHasNoHalfWrittenScan for every map GET /v1/maps lists.
::testing::AssertionResult AllMapsConsistent(httplib::Client& client, size_t* checked);

/// PRAGMA integrity_check of the database opened read-only: "ok" or the problems.
std::string IntegrityCheck(const std::string& db_path);

/// The seed of a test's random choices: $name when set, else a fresh random one; printed.
uint32_t SeedFromEnv(const char* name);

}  // namespace affmap::rtest
