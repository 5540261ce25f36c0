// Bad input: one table of malformed and hostile requests (clouds, upload meta, HTTP framing and
// headers, map names, query parameters, label bodies, tokens). Each case must get a 4xx among
// the statuses listed for it, with the one JSON error body whose code matches the status, and
// the server must answer GET /healthz afterwards. Nothing refused may be stored.
// docs/reliability-suite.md lists the same table.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <limits>
#include <vector>

#include "http_util.h"
#include "reliability_util.h"
#include "suite_server.h"

namespace affmap::rtest {
namespace {

using itest::RawExchange;
using itest::RawResponse;

constexpr char kWriteToken[] = "reliability-write-token";
constexpr char kReadToken[] = "reliability-read-token";
constexpr char kAdminToken[] = "reliability-admin-token";
constexpr char kTargetMap[] = "bad-input";     ///< every refused upload goes here
constexpr char kDataMap[] = "bad-input-data";  ///< one good scan, for queries and labels

/// A status and body, from httplib or a raw socket (status 0: no response).
struct Reply {
  int status = 0;
  std::string head;
  std::string body;
};

/// What a case may use: the client (with the admin token), the port, a segment id.
struct Context {
  httplib::Client& client;
  int port;
  int64_t segment_id;
};

/// One row of the table.
struct Case {
  std::string name;
  std::vector<int> statuses;  ///< the 4xx statuses accepted
  std::function<Reply(Context&)> send;
};

/// gtest prints a case by its name.
void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

Reply FromResult(const httplib::Result& res) {
  if (!res) return {};
  return {res->status, "", res->body};
}

Reply FromRaw(const RawResponse& raw) { return {raw.status, raw.head, raw.body}; }

httplib::Headers Admin() { return itest::Bearer(kAdminToken); }

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// The good 80 x 60 binary scene the PCD cases start from.
const std::string& GoodCloud() {
  static const std::string cloud = itest::BoxScenePcd(VariedScene(0), itest::PcdEncoding::kBinary);
  return cloud;
}

std::string GoodMeta() { return itest::BoxSceneMeta(VariedScene(0), "bad-input").dump(); }

Reply UploadCloud(Context& c, const std::string& cloud) {
  return FromResult(itest::UploadScanText(c.client, kTargetMap, cloud, GoodMeta(), Admin()));
}

Reply UploadMeta(Context& c, const std::string& meta_text) {
  return FromResult(itest::UploadScanText(c.client, kTargetMap, GoodCloud(), meta_text, Admin()));
}

std::string PoseMeta(const std::string& pose) { return R"({"sensor_pose": )" + pose + "}"; }

/// A PCD header with fields x y z rgb for the given data kind.
std::string PcdHeader(int width, int height, const std::string& data_kind) {
  return "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH " +
         std::to_string(width) + "\nHEIGHT " + std::to_string(height) +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(width * height) + "\nDATA " +
         data_kind + "\n";
}

/// x y z rgb of a plane 1.5 m in front of the sensor; every bad_every-th point gets bad_value
/// as x (bad_every 0: none, 1: all).
std::vector<float> PlanePoints(int width, int height, float bad_value, int bad_every) {
  std::vector<float> values;
  for (int i = 0; i < width * height; ++i) {
    const float x = 0.02f * static_cast<float>(i % width) - 0.3f;
    const float y = 0.02f * static_cast<float>(i / width) - 0.2f;
    values.insert(values.end(), {x, y, 1.5f, 0.0f});
    if (bad_every > 0 && (i + 1) % bad_every == 0) values[values.size() - 4] = bad_value;
  }
  return values;
}

std::string BinaryPcd(int width, int height, const std::vector<float>& values) {
  std::string out = PcdHeader(width, height, "binary");
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float));
  return out;
}

/// A binary_compressed PCD: field-major data as LZF literal runs, with the two size words
/// as given (negative: the true size).
std::string CompressedPcd(int width, int height, int64_t compressed_word, int64_t uncompressed_word,
                          bool garbage_stream) {
  const std::vector<float> values = PlanePoints(width, height, 0, 0);
  std::string field_major;
  for (int field = 0; field < 4; ++field) {
    for (size_t i = field; i < values.size(); i += 4) {
      field_major.append(reinterpret_cast<const char*>(&values[i]), sizeof(float));
    }
  }
  std::string stream;
  for (size_t at = 0; at < field_major.size(); at += 32) {
    const std::string run = field_major.substr(at, 32);
    stream += static_cast<char>(run.size() - 1);  // literal run of run.size() bytes
    stream += run;
  }
  if (garbage_stream) {
    stream[0] = static_cast<char>(0x3F);  // a back reference 8 KiB before the start
    stream[1] = static_cast<char>(0xFF);
  }
  const uint32_t sizes[2] = {
      static_cast<uint32_t>(compressed_word < 0 ? stream.size() : compressed_word),
      static_cast<uint32_t>(uncompressed_word < 0 ? field_major.size() : uncompressed_word)};
  std::string out = PcdHeader(width, height, "binary_compressed");
  out.append(reinterpret_cast<const char*>(sizes), sizeof sizes);
  return out + stream;
}

/// A raw request with the admin token and Connection: close; head_extra are header lines.
Reply Raw(Context& c, const std::string& request_line, const std::string& head_extra,
          const std::string& body = "") {
  return FromRaw(RawExchange(
      c.port, request_line + "\r\nHost: 127.0.0.1\r\nAuthorization: Bearer " + kAdminToken +
                  "\r\n" + head_extra + "Connection: close\r\n\r\n" + body));
}

std::string LabelsBody(const std::string& liftable_value) {
  return R"({"labels": {"pushable_forward": true, "pushable_backward": false,
             "pushable_left": false, "pushable_right": false, "liftable": )" +
         liftable_value + R"(, "graspable": false}})";
}

Reply PutLabels(Context& c, const std::string& body) {
  const std::string path =
      std::string("/v1/maps/") + kDataMap + "/segments/" + std::to_string(c.segment_id) + "/labels";
  return FromResult(c.client.Put(path.c_str(), Admin(), body, "application/json"));
}

Reply Get(Context& c, const std::string& path, const httplib::Headers& headers = Admin()) {
  return FromResult(c.client.Get(path.c_str(), headers));
}

std::string DataPath(const std::string& rest) { return std::string("/v1/maps/") + kDataMap + rest; }

std::vector<Case> PcdCases() {
  const std::string& good = GoodCloud();
  return {
      {"PcdTruncatedData",
       {400, 422},
       [&](Context& c) { return UploadCloud(c, good.substr(0, good.size() / 2)); }},
      {"PcdTruncatedHeader",
       {400, 415, 422},
       [&](Context& c) { return UploadCloud(c, good.substr(0, 40)); }},
      {"PcdPointsCountLies",
       {400, 422},
       [&](Context& c) { return UploadCloud(c, Replace(good, "POINTS 4800", "POINTS 9600")); }},
      {"PcdWidthLiesDataShort",
       {400, 422},
       [&](Context& c) {
         return UploadCloud(
             c, Replace(Replace(good, "WIDTH 80", "WIDTH 160"), "POINTS 4800", "POINTS 9600"));
       }},
      {"PcdHugeWidthHeight",
       {413, 422},
       [&](Context& c) {
         return UploadCloud(c, Replace(Replace(Replace(good, "WIDTH 80", "WIDTH 200000"),
                                               "HEIGHT 60", "HEIGHT 200000"),
                                       "POINTS 4800", "POINTS 40000000000"));
       }},
      {"PcdDimensionsOverflow32Bits",
       {400, 413, 422},
       [](Context& c) {
         return UploadCloud(c,
                            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                            "WIDTH 4294967295\nHEIGHT 4294967297\nPOINTS 1\nDATA ascii\n1 2 3\n");
       }},
      {"PcdNegativeWidth",
       {400, 422},
       [&](Context& c) { return UploadCloud(c, Replace(good, "WIDTH 80", "WIDTH -80")); }},
      {"PcdFieldSizeInvalid",
       {400, 415, 422},
       [&](Context& c) { return UploadCloud(c, Replace(good, "SIZE 4 4 4 4", "SIZE 4 4 3 4")); }},
      {"PcdUnknownDataKind",
       {400, 415, 422},
       [&](Context& c) { return UploadCloud(c, Replace(good, "DATA binary", "DATA gzip")); }},
      {"PcdCompressedSizeBeyondBody",
       {400, 422},
       [](Context& c) { return UploadCloud(c, CompressedPcd(16, 12, 0x7FFFFFFF, -1, false)); }},
      {"PcdCompressedWrongUncompressedSize",
       {400, 422},
       [](Context& c) { return UploadCloud(c, CompressedPcd(16, 12, -1, 100, false)); }},
      {"PcdCompressedHugeUncompressedSize",
       {400, 413, 422},
       [](Context& c) { return UploadCloud(c, CompressedPcd(16, 12, -1, 0xFFFFFFF0u, false)); }},
      {"PcdCompressedCorruptStream",
       {400, 422},
       [](Context& c) { return UploadCloud(c, CompressedPcd(16, 12, -1, -1, true)); }},
      {"PcdInfPoints",
       {400, 422},
       [](Context& c) {
         return UploadCloud(c, BinaryPcd(16, 12, PlanePoints(16, 12, INFINITY, 7)));
       }},
      {"PcdAsciiNegativeInf",
       {400, 422},
       [](Context& c) {
         return UploadCloud(c,
                            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                            "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n0 0 1.5\n-inf 0 1.5\n");
       }},
      {"PcdAllNaN",
       {400, 422},
       [](Context& c) {
         return UploadCloud(c, BinaryPcd(16, 12, PlanePoints(16, 12, NAN, 1)));  // x NaN = none
       }},
      {"PlyHugeVertexCount",
       {400, 413, 422},
       [](Context& c) {
         return UploadCloud(c,
                            "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                            "property float x\nproperty float y\nproperty float z\n"
                            "end_header\n" +
                                std::string(36, '\0'));
       }},
      {"CloudEmpty", {400, 415, 422}, [](Context& c) { return UploadCloud(c, ""); }},
      {"CloudNeitherPcdNorPly",
       {415},
       [](Context& c) {
         return UploadCloud(c, "\x89PNG\r\n\x1a\n this is an image, not a cloud");
       }},
  };
}

std::vector<Case> MetaCases() {
  return {
      {"MetaNotJson", {400}, [](Context& c) { return UploadMeta(c, "{\"name\": "); }},
      {"MetaNotAnObject", {400}, [](Context& c) { return UploadMeta(c, "[1, 2, 3]"); }},
      {"MetaUnknownField", {400}, [](Context& c) { return UploadMeta(c, R"({"nmae": "typo"})"); }},
      {"MetaPoseNaN",
       {400},
       [](Context& c) {
         return UploadMeta(c, PoseMeta(R"({"t": [NaN, 0, 1], "q": [1, 0, 0, 0]})"));
       }},
      {"MetaPoseInfLike",
       {400, 422},
       [](Context& c) {
         return UploadMeta(c, PoseMeta(R"({"t": [1e999, 0, 1], "q": [1, 0, 0, 0]})"));
       }},
      {"MetaQuaternionInfLike",
       {400, 422},
       [](Context& c) {
         return UploadMeta(c, PoseMeta(R"({"t": [0, 0, 1], "q": [-1e400, 0, 0, 0]})"));
       }},
      {"MetaQuaternionNotUnit",
       {422},
       [](Context& c) {
         return UploadMeta(c, PoseMeta(R"({"t": [0, 0, 1], "q": [1, 1, 0, 0]})"));
       }},
      {"MetaQuaternionZero",
       {422},
       [](Context& c) {
         return UploadMeta(c, R"({"base_pose": {"t": [0, 0, 0], "q": [0, 0, 0, 0]}})");
       }},
      {"MetaTranslationWrongArity",
       {400, 422},
       [](Context& c) { return UploadMeta(c, PoseMeta(R"({"t": [0, 0], "q": [1, 0, 0, 0]})")); }},
      {"MetaNameTooLong",
       {400, 422},
       [](Context& c) { return UploadMeta(c, R"({"name": ")" + std::string(300, 'n') + "\"}"); }},
      {"MetaCapturedAtNotATime",
       {400, 422},
       [](Context& c) { return UploadMeta(c, R"({"captured_at": "yesterday, around noon"})"); }},
  };
}

std::vector<Case> HttpCases() {
  const std::string upload = std::string("POST /v1/maps/") + kTargetMap + "/scans HTTP/1.1";
  return {
      {"UploadAsJson",
       {415},
       [](Context& c) {
         return FromResult(c.client.Post((std::string("/v1/maps/") + kTargetMap + "/scans").c_str(),
                                         Admin(), "{}", "application/json"));
       }},
      {"MapPutAsTextPlain",
       {415},
       [](Context& c) {
         return FromResult(c.client.Put("/v1/maps/plain-text", Admin(), "{}", "text/plain"));
       }},
      {"MultipartNoClosingBoundary",
       {400},
       [upload](Context& c) {
         const std::string body =
             "--x\r\nContent-Disposition: form-data; name=\"meta\"\r\n\r\n{}\r\n--x\r\n"
             "Content-Disposition: form-data; name=\"cloud\"\r\n\r\nVERSION 0.7\n";
         return Raw(c, upload,
                    "Content-Type: multipart/form-data; boundary=x\r\nContent-Length: " +
                        std::to_string(body.size()) + "\r\n",
                    body);
       }},
      {"MultipartMissingCloud",
       {400},
       [](Context& c) {
         httplib::MultipartFormDataItems only_meta = {{"meta", GoodMeta(), "", "application/json"}};
         return FromResult(c.client.Post((std::string("/v1/maps/") + kTargetMap + "/scans").c_str(),
                                         Admin(), only_meta));
       }},
      {"ChunkedBodyWithNoEnd",
       {411},
       [upload](Context& c) {
         return Raw(c, upload,
                    "Content-Type: multipart/form-data; boundary=x\r\n"
                    "Transfer-Encoding: chunked\r\n",
                    "100000\r\n--x\r\nContent-Disposition: form-data; name=\"cloud\"\r\n\r\nVER");
       }},
      {"HeaderLinesTooMany",
       {413},
       [](Context& c) {
         std::string lines;
         for (int i = 0; i < 2000; ++i) lines += "X-Filler-" + std::to_string(i) + ": f\r\n";
         return Raw(c, "GET /v1/maps HTTP/1.1", lines);
       }},
      // The contract says 413; a single line over httplib's 8 KiB line limit gets 400 (see
      // docs/reliability-suite.md, findings).
      {"HeaderValueHuge",
       {400, 413},
       [](Context& c) {
         return Raw(c, "GET /v1/maps HTTP/1.1", "X-Big: " + std::string(64 * 1024, 'b') + "\r\n");
       }},
      {"HeaderValueBareCr",
       {400},
       [](Context& c) { return Raw(c, "GET /v1/maps HTTP/1.1", "X-Note: a\rInjected: yes\r\n"); }},
      {"HeaderValueEncodedCrLf",
       {400},
       [](Context& c) {
         return Raw(c, "GET /v1/maps HTTP/1.1", "X-Note: a%0D%0AInjected: yes\r\n");
       }},
      {"ContentLengthNotANumber",
       {400},
       [](Context& c) {
         return Raw(c, "PUT /v1/maps/cl HTTP/1.1",
                    "Content-Type: application/json\r\nContent-Length: 12abc\r\n", "{}");
       }},
      {"ContentLengthBeyondLimit",
       {413},
       [upload](Context& c) {
         return Raw(c, upload,
                    "Content-Type: multipart/form-data; boundary=x\r\n"
                    "Content-Length: 1000000000000\r\n",
                    "--x\r\n");
       }},
      {"MethodNotAllowed",
       {405},
       [](Context& c) { return FromResult(c.client.Delete("/v1/maps", Admin())); }},
  };
}

std::vector<Case> NameAndQueryCases() {
  return {
      {"MapNameEncodedTraversal",
       {400, 404},
       [](Context& c) { return Raw(c, "GET /v1/maps/..%2F..%2Fetc/scans HTTP/1.1", ""); }},
      {"MapNameTraversalUpload",
       {400, 404},
       [](Context& c) {
         return FromResult(
             itest::UploadScanText(c.client, "..%2F..%2Ftmp", GoodCloud(), GoodMeta(), Admin()));
       }},
      {"MapNameDotDotPut",
       {400, 404},
       [](Context& c) {
         return FromResult(c.client.Put("/v1/maps/a..b", Admin(), "{}", "application/json"));
       }},
      {"MapNameNulByte",
       {400, 404},
       [](Context& c) { return Raw(c, "GET /v1/maps/a%00b HTTP/1.1", ""); }},
      {"MapNameTooLong",
       {400, 404},
       [](Context& c) {
         return FromResult(c.client.Put(("/v1/maps/" + std::string(65, 'a')).c_str(), Admin(), "{}",
                                        "application/json"));
       }},
      {"MapPutUnknownField",
       {400},
       [](Context& c) {
         return FromResult(c.client.Put("/v1/maps/unknown-field", Admin(), R"({"resolution": 0.1})",
                                        "application/json"));
       }},
      {"MapPutResolutionOutOfRange",
       {400, 422},
       [](Context& c) {
         return FromResult(c.client.Put("/v1/maps/zero-res", Admin(), R"({"resolution_m": 0})",
                                        "application/json"));
       }},
      {"QueryLimitZero", {400}, [](Context& c) { return Get(c, DataPath("/segments?limit=0")); }},
      {"QueryLimitNotANumber",
       {400},
       [](Context& c) { return Get(c, DataPath("/scans?limit=ten")); }},
      {"QueryOffsetNegative",
       {400},
       [](Context& c) { return Get(c, DataPath("/segments?offset=-1")); }},
      {"QueryBboxWrongArity",
       {400},
       [](Context& c) { return Get(c, DataPath("/segments?bbox=1,2,3")); }},
      {"QueryMinPNaN",
       {400, 422},
       [](Context& c) { return Get(c, DataPath("/segments?affordance=liftable&min_p=nan")); }},
      {"QueryRobotPoseInf",
       {400, 422},
       [](Context& c) {
         return Get(c, DataPath("/candidates?affordance=liftable&robot_pose=inf,0,0"));
       }},
      {"QueryUnknownAffordance",
       {400, 422},
       [](Context& c) { return Get(c, DataPath("/candidates?affordance=edible")); }},
      {"QueryOccupancyNotANumber",
       {400},
       [](Context& c) { return Get(c, DataPath("/occupancy?x=1&y=zero&z=0")); }},
      {"LabelsNotBoolean",
       {400, 422},
       [](Context& c) { return PutLabels(c, LabelsBody("\"yes\"")); }},
      {"LabelsUnknownKey",
       {400},
       [](Context& c) {
         return PutLabels(c, Replace(LabelsBody("true"), "\"graspable\"", "\"edible\""));
       }},
      {"LabelsApplyToUnknown",
       {400, 422},
       [](Context& c) {
         return PutLabels(c, Replace(LabelsBody("true"), "}}", R"(}, "apply_to": "everything"})"));
       }},
  };
}

std::vector<Case> TokenCases() {
  return {
      {"TokenMissing", {401}, [](Context& c) { return Get(c, "/v1/maps", {}); }},
      {"TokenUnknown",
       {401},
       [](Context& c) { return Get(c, "/v1/maps", itest::Bearer("guess")); }},
      {"TokenNotBearer",
       {401},
       [](Context& c) {
         return Get(c, "/v1/maps", {{"Authorization", std::string("Basic ") + kAdminToken}});
       }},
      {"TokenPrefixOfRealOne",
       {401},
       [](Context& c) {
         return Get(c, "/v1/maps", itest::Bearer(std::string(kAdminToken).substr(0, 8)));
       }},
      {"TokenReadRoleUploads",
       {403},
       [](Context& c) {
         return FromResult(itest::UploadScanText(c.client, kTargetMap, GoodCloud(), GoodMeta(),
                                                 itest::Bearer(kReadToken)));
       }},
      {"TokenWriteRoleDeletes",
       {403},
       [](Context& c) {
         return FromResult(
             c.client.Delete(DataPath("/scans/1").c_str(), itest::Bearer(kWriteToken)));
       }},
  };
}

std::vector<Case> AllCases() {
  std::vector<Case> all;
  for (auto group : {PcdCases(), MetaCases(), HttpCases(), NameAndQueryCases(), TokenCases()}) {
    all.insert(all.end(), group.begin(), group.end());
  }
  return all;
}

class BadInputTest : public ::testing::TestWithParam<Case> {
 protected:
  static void SetUpTestSuite() {
    itest::ServerOptions options;
    options.config_json =
        std::string(R"({"tokens": [)") + R"({"token": ")" + kReadToken +
        R"(", "role": "read", "name": "r"},)" + R"({"token": ")" + kWriteToken +
        R"(", "role": "write", "name": "w"},)" + R"({"token": ")" + kAdminToken +
        R"(", "role": "admin", "name": "a"}], "limits": {"max_header_bytes": 16384}})";
    if (!server_.Start(options)) return;
    auto client = server_.get()->Client();
    auto res = itest::UploadScan(*client, kDataMap, GoodCloud(), json::parse(GoodMeta()), Admin());
    if (res && res->status == 201) {
      json segments = itest::BodyJson(client->Get(DataPath("/segments?limit=1").c_str(), Admin()));
      if (!segments["segments"].empty()) segment_id_ = segments["segments"][0]["id"];
    }
  }
  static void TearDownTestSuite() {
    if (server_.ok()) {
      auto client = server_.get()->Client();
      auto target =
          client->Get((std::string("/v1/maps/") + kTargetMap + "/scans").c_str(), Admin());
      if (target && target->status == 200) {
        EXPECT_EQ(itest::BodyJson(target)["total"], 0) << "a refused upload was stored";
      }
      auto data = itest::BodyJson(client->Get(DataPath("/scans").c_str(), Admin()));
      EXPECT_EQ(data["total"], 1) << "the one good scan is not all the data map holds";
    }
    server_.Stop();
  }

  static inline itest::SuiteServer server_;
  static inline int64_t segment_id_ = 0;
};

/// The error code docs/server-api.md gives a 4xx status ("" for none).
std::string ContractCode(int status) {
  switch (status) {
    case 400:
      return "bad_request";
    case 401:
      return "unauthorized";
    case 403:
      return "forbidden";
    case 404:
      return "not_found";
    case 405:
      return "method_not_allowed";
    case 409:
      return "conflict";
    case 411:
      return "length_required";
    case 413:
      return "payload_too_large";
    case 415:
      return "unsupported_media_type";
    case 422:
      return "invalid_value";
    default:
      return "";
  }
}

/// The reply is a 4xx among the case's statuses with the error body of its code.
::testing::AssertionResult IsRefusal(const Reply& reply, const std::vector<int>& statuses) {
  bool listed = false;
  for (int s : statuses) listed = listed || s == reply.status;
  if (!listed || reply.status < 400 || reply.status > 499) {
    return ::testing::AssertionFailure() << "status " << reply.status << " (expected one of the "
                                         << "listed 4xx); head: " << reply.head.substr(0, 200)
                                         << "; body: " << reply.body.substr(0, 300);
  }
  const json body = json::parse(reply.body, nullptr, false);
  auto shape = itest::MatchesSchema(body, "common.schema.json#/$defs/error");
  if (!shape) return ::testing::AssertionFailure() << "error body: " << shape.message();
  const std::string code = body["error"]["code"].get<std::string>();
  if (code != ContractCode(reply.status)) {
    return ::testing::AssertionFailure() << "status " << reply.status << " with code " << code;
  }
  return ::testing::AssertionSuccess();
}

TEST_P(BadInputTest, RefusedWithJsonErrorAndServerKeepsServing) {
  AFFMAP_REQUIRE_SERVER(server_);
  ASSERT_GT(segment_id_, 0) << "the suite's good upload failed";
  auto client = server_.get()->Client();
  Context context{*client, server_.get()->port(), segment_id_};
  const Reply reply = GetParam().send(context);
  EXPECT_TRUE(IsRefusal(reply, GetParam().statuses));
  const json body = json::parse(reply.body, nullptr, false);
  std::cout << "[ refused  ] " << reply.status << " "
            << (body.is_object() ? body["error"].value("message", "") : reply.body.substr(0, 80))
            << "\n";
  auto health = server_.get()->Client()->Get("/healthz");
  ASSERT_TRUE(health && health->status == 200)
      << "server down after " << GetParam().name << ": " << itest::Describe(health) << "\nstderr:\n"
      << server_.get()->StderrText();
}

INSTANTIATE_TEST_SUITE_P(Table, BadInputTest, ::testing::ValuesIn(AllCases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.name;
                         });

/// The generators behind the table make good input when not tampered with, so each refusal
/// is about the one thing a case breaks.
class GeneratorSanityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (auto missing = itest::MissingBinaryMessage(); !missing.empty()) GTEST_FAIL() << missing;
    ASSERT_TRUE(process_.Start({}).serving) << process_.StderrText();
  }
  itest::ServerProcess process_;
};

TEST_F(GeneratorSanityTest, UntamperedCloudsAreAccepted) {
  auto client = process_.Client();
  const json meta = itest::BoxSceneMeta(VariedScene(0), "sane");
  EXPECT_TRUE(itest::IsJson(itest::UploadScan(*client, "sane", GoodCloud(), meta), 201, ""));
  EXPECT_TRUE(itest::IsJson(
      itest::UploadScan(*client, "sane", CompressedPcd(16, 12, -1, -1, false), meta), 201, ""));
  EXPECT_TRUE(itest::IsJson(
      itest::UploadScan(*client, "sane", BinaryPcd(16, 12, PlanePoints(16, 12, 0, 0)), meta), 201,
      ""));
  EXPECT_EQ(process_.Stop(), 0) << process_.StderrText();
}

/// Extreme but well-formed clouds: accepted or refused with 422, never a 5xx or a crash.
TEST_F(GeneratorSanityTest, ExtremeCoordinatesAreNot5xx) {
  auto client = process_.Client();
  const json meta = itest::BoxSceneMeta(VariedScene(0), "extreme");
  for (float value : {3e38f, -3e38f, 1e-40f, 1e20f}) {
    auto res = itest::UploadScan(*client, "extreme",
                                 BinaryPcd(16, 12, PlanePoints(16, 12, value, 2)), meta);
    ASSERT_TRUE(res) << "no answer for x = " << value << "\nstderr:\n" << process_.StderrText();
    EXPECT_TRUE(res->status == 201 || res->status == 422) << value << ": " << itest::Describe(res);
  }
  auto health = client->Get("/healthz");
  EXPECT_TRUE(health && health->status == 200) << itest::Describe(health);
  EXPECT_EQ(process_.Stop(), 0) << process_.StderrText();
}

}  // namespace
}  // namespace affmap::rtest
