#include "reliability_util.h"

#include <sqlite3.h>

#include <cstdlib>
#include <iostream>
#include <sstream>

#include "http_util.h"

namespace affmap::rtest {
namespace {

constexpr int kPageLimit = 1000;

std::string SetText(const std::set<int64_t>& ids) {
  std::ostringstream out;
  const char* separator = "";
  out << "{";
  for (int64_t id : ids) {
    out << separator << id;
    separator = ",";
  }
  out << "}";
  return out.str();
}

/// Every scan id (with its num_segments) that the map's scan list holds, paged.
bool ListScans(httplib::Client& client, const std::string& map, std::vector<json>* scans,
               std::string* error) {
  for (int offset = 0;; offset += kPageLimit) {
    json page = GetJson(client,
                        "/v1/maps/" + map + "/scans?limit=" + std::to_string(kPageLimit) +
                            "&offset=" + std::to_string(offset),
                        error);
    if (page.is_discarded()) return false;
    for (const json& scan : page["scans"]) scans->push_back(scan);
    if (page["scans"].size() < static_cast<size_t>(kPageLimit)) return true;
  }
}

}  // namespace

itest::BoxScene VariedScene(int index) {
  itest::BoxScene scene;
  const bool larger = index % 3 == 2;
  scene.width_px = larger ? 96 : 80;
  scene.height_px = larger ? 72 : 60;
  scene.focal_px = larger ? 78 : 65;
  const double shift_m = 0.05 * (index % 5) - 0.1;  // stays on the 0.05 m grid
  scene.box_min_m[1] += shift_m;
  scene.box_max_m[1] += shift_m;
  return scene;
}

AckedScan AckFromBody(const json& body, const std::string& map, const itest::BoxScene& scene) {
  AckedScan ack;
  ack.map = map;
  ack.id = body.value("id", int64_t{0});
  ack.num_points = body.value("num_points", int64_t{-1});
  ack.num_segments = body.value("num_segments", int64_t{-1});
  ack.width_px = scene.width_px;
  ack.height_px = scene.height_px;
  return ack;
}

json GetJson(httplib::Client& client, const std::string& path, std::string* error) {
  auto res = client.Get(path.c_str());
  if (!res || res->status != 200) {
    *error = "GET " + path + ": " + itest::Describe(res);
    return json::value_t::discarded;
  }
  json body = json::parse(res->body, nullptr, false);
  if (body.is_discarded()) *error = "GET " + path + ": not JSON: " + res->body.substr(0, 200);
  return body;
}

bool ScanSegmentIds(httplib::Client& client, const std::string& map, int64_t scan_id,
                    std::set<int64_t>* ids, int64_t* total, std::string* error) {
  for (int offset = 0;; offset += kPageLimit) {
    json page =
        GetJson(client,
                "/v1/maps/" + map + "/segments?scan=" + std::to_string(scan_id) +
                    "&limit=" + std::to_string(kPageLimit) + "&offset=" + std::to_string(offset),
                error);
    if (page.is_discarded()) return false;
    *total = page.value("total", int64_t{-1});
    for (const json& segment : page["segments"]) {
      if (segment.value("scan", int64_t{0}) != scan_id) {
        *error = "segments?scan=" + std::to_string(scan_id) + " listed " + segment.dump();
        return false;
      }
      ids->insert(segment["id"].get<int64_t>());
    }
    if (page["segments"].size() < static_cast<size_t>(kPageLimit)) return true;
  }
}

bool SegmentationIds(httplib::Client& client, const std::string& map, int64_t scan_id,
                     std::set<int64_t>* ids, size_t* entries, std::string* error) {
  json seg = GetJson(
      client, "/v1/maps/" + map + "/scans/" + std::to_string(scan_id) + "/segmentation", error);
  if (seg.is_discarded()) return false;
  const json& points = seg["point_segment"];
  if (!points.is_array()) {
    *error = "segmentation of scan " + std::to_string(scan_id) + " has no point_segment array";
    return false;
  }
  *entries = points.size();
  for (const json& id : points) {
    if (id.get<int64_t>() != -1) ids->insert(id.get<int64_t>());
  }
  return true;
}

::testing::AssertionResult ScanIsWhole(httplib::Client& client, const AckedScan& ack) {
  const std::string name = ack.map + "/" + std::to_string(ack.id);
  std::string error;
  json scan = GetJson(client, "/v1/maps/" + ack.map + "/scans/" + std::to_string(ack.id), &error);
  if (scan.is_discarded()) return ::testing::AssertionFailure() << "scan " << name << ": " << error;
  if (scan.value("num_points", int64_t{-2}) != ack.num_points ||
      scan.value("num_segments", int64_t{-2}) != ack.num_segments) {
    return ::testing::AssertionFailure()
           << "scan " << name << " answered num_points " << ack.num_points << ", num_segments "
           << ack.num_segments << " at upload; now " << scan.dump().substr(0, 300);
  }
  std::set<int64_t> from_segmentation, listed;
  size_t entries = 0;
  int64_t total = 0;
  if (!SegmentationIds(client, ack.map, ack.id, &from_segmentation, &entries, &error) ||
      !ScanSegmentIds(client, ack.map, ack.id, &listed, &total, &error)) {
    return ::testing::AssertionFailure() << "scan " << name << ": " << error;
  }
  const size_t expected_entries = static_cast<size_t>(ack.width_px) * ack.height_px;
  if (entries != expected_entries) {
    return ::testing::AssertionFailure() << "scan " << name << ": segmentation has " << entries
                                         << " entries, expected " << expected_entries;
  }
  if (from_segmentation != listed || total != ack.num_segments ||
      static_cast<int64_t>(listed.size()) != ack.num_segments) {
    return ::testing::AssertionFailure()
           << "scan " << name << ": segmentation ids " << SetText(from_segmentation)
           << ", segments?scan= lists " << SetText(listed) << " (total " << total
           << "), num_segments at upload " << ack.num_segments;
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult MapHasNoHalfWrittenScan(httplib::Client& client, const std::string& map,
                                                   size_t* checked) {
  std::vector<json> scans;
  std::string error;
  if (!ListScans(client, map, &scans, &error)) return ::testing::AssertionFailure() << error;
  for (const json& scan : scans) {
    const int64_t id = scan["id"].get<int64_t>();
    std::set<int64_t> from_segmentation, listed;
    size_t entries = 0;
    int64_t total = 0;
    if (!ScanSegmentIds(client, map, id, &listed, &total, &error) ||
        !SegmentationIds(client, map, id, &from_segmentation, &entries, &error)) {
      return ::testing::AssertionFailure() << "listed scan " << map << "/" << id << ": " << error;
    }
    const int64_t num_segments = scan.value("num_segments", int64_t{-1});
    const int64_t expected_entries = scan.value("width", 0) * scan.value("height", 0);
    if (total != num_segments || from_segmentation != listed ||
        static_cast<int64_t>(entries) != expected_entries) {
      return ::testing::AssertionFailure()
             << "half-written scan " << map << "/" << id << ": num_segments " << num_segments
             << ", segments?scan= total " << total << " ids " << SetText(listed)
             << ", segmentation ids " << SetText(from_segmentation) << " in " << entries
             << " entries (width x height " << expected_entries << ")";
    }
    ++*checked;
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult AllMapsConsistent(httplib::Client& client, size_t* checked) {
  std::string error;
  json maps = GetJson(client, "/v1/maps", &error);
  if (maps.is_discarded()) return ::testing::AssertionFailure() << error;
  for (const json& map : maps["maps"]) {
    auto result = MapHasNoHalfWrittenScan(client, map["name"].get<std::string>(), checked);
    if (!result) return result;
  }
  return ::testing::AssertionSuccess();
}

std::string IntegrityCheck(const std::string& db_path) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    const std::string error = db ? sqlite3_errmsg(db) : "cannot open";
    sqlite3_close(db);
    return "open failed: " + error;
  }
  std::string result;
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &statement, nullptr) == SQLITE_OK) {
    while (sqlite3_step(statement) == SQLITE_ROW) {
      if (!result.empty()) result += "; ";
      result += reinterpret_cast<const char*>(sqlite3_column_text(statement, 0));
    }
  } else {
    result = std::string("prepare failed: ") + sqlite3_errmsg(db);
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return result.empty() ? "no answer" : result;
}

uint32_t SeedFromEnv(const char* name) {
  const char* value = std::getenv(name);
  const uint32_t seed = value != nullptr && *value != '\0'
                            ? static_cast<uint32_t>(std::strtoul(value, nullptr, 10))
                            : std::random_device{}();
  std::cout << "[ seed     ] " << name << "=" << seed << " (set it to repeat this run)\n";
  ::testing::Test::RecordProperty(name, std::to_string(seed));
  return seed;
}

}  // namespace affmap::rtest
