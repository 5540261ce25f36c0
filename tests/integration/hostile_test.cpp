// Malformed and hostile requests against one open server: each gets its 4xx with the one error
// body, and the server goes on answering GET /healthz.
#include <gtest/gtest.h>

#include <filesystem>

#include "http_util.h"
#include "suite_server.h"
#include "test_clouds.h"

namespace affmap::itest {
namespace {

class HostileTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_.Start({}); }
  static void TearDownTestSuite() { server_.Stop(); }

  void SetUp() override {
    AFFMAP_REQUIRE_SERVER(server_);
    client_ = server_.get()->Client();
  }
  void TearDown() override {
    if (!server_.ok()) return;
    auto health = client_->Get("/healthz");
    EXPECT_TRUE(health && health->status == 200)
        << "server down after the test: " << Describe(health) << "\nstderr:\n"
        << server_.get()->StderrText();
  }

  int port() const { return server_.get()->port(); }
  httplib::Result Upload(const std::string& cloud, const std::string& meta_text) {
    return UploadScanText(*client_, "hostile", cloud, meta_text);
  }
  static std::string GoodMeta() { return BoxSceneMeta(BoxScene{}, "ok").dump(); }
  static std::string SmallCloud() {
    BoxScene scene;
    scene.width_px = 80;
    scene.height_px = 60;
    scene.focal_px = 65;
    return BoxScenePcd(scene, PcdEncoding::kBinary);
  }

  static inline SuiteServer server_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(HostileTest, MetaErrors) {
  const std::string cloud = SmallCloud();
  EXPECT_TRUE(IsError(Upload(cloud, "{\"name\": "), 400, "bad_request"));
  EXPECT_TRUE(IsError(Upload(cloud, R"({"nmae": "typo"})"), 400, "bad_request"));
  EXPECT_TRUE(IsError(Upload(cloud, R"({"sensor_pose": {"t": [0, 0, 1], "q": [1, 1, 0, 0]}})"), 422,
                      "invalid_value"));
  EXPECT_TRUE(IsError(Upload(cloud, R"({"base_pose": {"t": [0, 0, 0], "q": [0.5, 0, 0, 0]}})"), 422,
                      "invalid_value"));
  // JSON has no NaN: the text NaN is malformed JSON.
  EXPECT_TRUE(IsError(Upload(cloud, R"({"sensor_pose": {"t": [NaN, 0, 1], "q": [1, 0, 0, 0]}})"),
                      400, "bad_request"));
  EXPECT_TRUE(IsErrorAmong(
      Upload(cloud, R"({"sensor_pose": {"t": [1e999, 0, 1], "q": [1, 0, 0, 0]}})"), {400, 422}));
  EXPECT_TRUE(
      IsErrorAmong(Upload(cloud, R"({"name": ")" + std::string(300, 'n') + "\"}"), {400, 422}));
  json meta_list = BodyJson(client_->Get("/v1/maps/hostile/scans"));
  if (meta_list.contains("total")) {
    EXPECT_EQ(meta_list["total"], 0) << "a refused upload was stored";
  }
}

TEST_F(HostileTest, WrongContentTypes) {
  auto json_body = client_->Post("/v1/maps/hostile/scans", "{}", "application/json");
  EXPECT_TRUE(IsError(json_body, 415, "unsupported_media_type"));
  auto text = client_->Post("/v1/maps/hostile/scans", "hello", "text/plain");
  EXPECT_TRUE(IsError(text, 415, "unsupported_media_type"));
  EXPECT_TRUE(IsError(Upload("this is neither a PCD nor a PLY file\n", GoodMeta()), 415,
                      "unsupported_media_type"));
  auto models = client_->Post("/v1/models", R"({"synthetic_seeds": "1"})", "text/plain");
  EXPECT_TRUE(IsError(models, 415, "unsupported_media_type"));
}

TEST_F(HostileTest, MalformedMultipart) {
  auto garbage = client_->Post("/v1/maps/hostile/scans", "--x\r\nnot a part",
                               "multipart/form-data; boundary=x");
  EXPECT_TRUE(IsError(garbage, 400, "bad_request"));
  httplib::MultipartFormDataItems only_meta = {{"meta", GoodMeta(), "", "application/json"}};
  EXPECT_TRUE(IsError(client_->Post("/v1/maps/hostile/scans", httplib::Headers{}, only_meta), 400,
                      "bad_request"));
}

TEST_F(HostileTest, TruncatedPcd) {
  const std::string cloud = SmallCloud();
  EXPECT_TRUE(IsErrorAmong(Upload(cloud.substr(0, cloud.size() / 2), GoodMeta()), {400, 422}));
  EXPECT_TRUE(IsErrorAmong(Upload(cloud.substr(0, 200), GoodMeta()), {400, 415, 422}));
  EXPECT_TRUE(IsErrorAmong(Upload("", GoodMeta()), {400, 415, 422}));
}

TEST_F(HostileTest, HugeWidthHeightHeader) {
  const std::string header =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
      "WIDTH 200000\nHEIGHT 200000\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 40000000000\nDATA binary\n";
  EXPECT_TRUE(IsErrorAmong(Upload(header + std::string(1200, '\0'), GoodMeta()), {413, 422}));
  const std::string ascii =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
      "WIDTH 4294967295\nHEIGHT 4294967295\nPOINTS 1\nDATA ascii\n1 2 3\n";
  EXPECT_TRUE(IsErrorAmong(Upload(ascii, GoodMeta()), {413, 422}));
}

TEST_F(HostileTest, ChunkedBodyWithNoEnd) {
  const RawResponse res = RawExchange(
      port(),
      "POST /v1/maps/hostile/scans HTTP/1.1\r\nHost: 127.0.0.1\r\n"
      "Content-Type: multipart/form-data; boundary=x\r\nTransfer-Encoding: chunked\r\n\r\n"
      "100000\r\n--x\r\nContent-Disposition: form-data; name=\"cloud\"\r\n\r\nVERSION");
  EXPECT_EQ(res.status, 411) << res.head;
  json body = json::parse(res.body, nullptr, false);
  EXPECT_TRUE(MatchesSchema(body, "common.schema.json#/$defs/error")) << res.body;
}

TEST_F(HostileTest, ManyHeaderLines) {
  std::string request = "GET /v1/maps HTTP/1.1\r\nHost: 127.0.0.1\r\n";
  for (int i = 0; i < 2000; ++i)
    request += "X-Filler-" + std::to_string(i) + ": " + std::string(40, 'f') + "\r\n";
  request += "Connection: close\r\n\r\n";
  const RawResponse res = RawExchange(port(), request);
  EXPECT_EQ(res.status, 413) << "contract: 413 for a header beyond the limits; got " << res.head;
}

TEST_F(HostileTest, OneHugeHeader) {
  const std::string request =
      "GET /v1/maps HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: " + std::string(7000, 'b') +
      "\r\nX-Big2: " + std::string(7000, 'b') + "\r\nX-Big3: " + std::string(7000, 'b') +
      "\r\nConnection: close\r\n\r\n";
  const RawResponse res = RawExchange(port(), request);
  EXPECT_EQ(res.status, 413) << res.head;
}

TEST_F(HostileTest, HeaderValueWithEncodedCrLf) {
  const RawResponse res =
      RawExchange(port(),
                  "GET /v1/maps HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Note: a%0D%0AInjected: yes\r\n"
                  "Connection: close\r\n\r\n");
  EXPECT_EQ(res.status, 400) << res.head;
  EXPECT_EQ(res.head.find("Injected"), std::string::npos) << res.head;
  json body = json::parse(res.body, nullptr, false);
  EXPECT_TRUE(MatchesSchema(body, "common.schema.json#/$defs/error")) << res.body;
}

TEST_F(HostileTest, ClientSentRemoteAddr) {
  const RawResponse res =
      RawExchange(port(),
                  "GET /v1/maps HTTP/1.1\r\nHost: 127.0.0.1\r\nREMOTE_ADDR: 10.1.2.3\r\n"
                  "Connection: close\r\n\r\n");
  EXPECT_EQ(res.status, 400) << res.head;
}

TEST_F(HostileTest, BadContentLength) {
  const RawResponse res = RawExchange(
      port(),
      "PUT /v1/maps/cl HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
      "Content-Length: 12abc\r\nConnection: close\r\n\r\n{}");
  EXPECT_EQ(res.status, 400) << res.head;
  // A body shorter than announced, then the client goes away.
  RawExchange(port(),
              "PUT /v1/maps/cl HTTP/1.1\r\nHost: 127.0.0.1\r\n"
              "Content-Type: application/json\r\nContent-Length: 1000\r\n\r\n{\"resol",
              1);
}

TEST_F(HostileTest, PathTraversalInMapNames) {
  for (const char* path :
       {"/v1/maps/..%2F..%2Fetc/scans", "/v1/maps/a..b", "/v1/maps/..", "/v1/maps/%2e%2e/scans",
        "/v1/maps/a%2Fb/scans", "/v1/maps/-a", "/v1/maps/a%00b"}) {
    const RawResponse get =
        RawExchange(port(), std::string("GET ") + path +
                                " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
    EXPECT_TRUE(get.status == 400 || get.status == 404) << path << ": " << get.head;
    json body = json::parse(get.body, nullptr, false);
    EXPECT_TRUE(MatchesSchema(body, "common.schema.json#/$defs/error")) << path << ": " << get.body;
  }
  const std::string long_name(65, 'a');
  EXPECT_TRUE(IsErrorAmong(
      client_->Put(("/v1/maps/" + long_name).c_str(), "{}", "application/json"), {400, 404}));
  // Uploads to such names create nothing, in the data dir or beside it.
  for (const char* map : {"..%2F..%2Fetc", "a..b", "..", "%2e%2e"}) {
    EXPECT_TRUE(IsErrorAmong(UploadScanText(*client_, map, SmallCloud(), GoodMeta()), {400, 404}))
        << map;
  }
  json maps = BodyJson(client_->Get("/v1/maps"));
  for (const auto& map : maps["maps"]) {
    EXPECT_EQ(map["name"].get<std::string>().find(".."), std::string::npos) << map.dump();
  }
  std::vector<std::string> beside;
  for (const auto& entry : std::filesystem::directory_iterator(server_.get()->root_dir())) {
    beside.push_back(entry.path().filename().string());
  }
  EXPECT_EQ(beside, std::vector<std::string>{"data"})
      << "something was written beside the data dir";
  EXPECT_FALSE(std::filesystem::exists("/etc/scans"));
}

}  // namespace
}  // namespace affmap::itest
