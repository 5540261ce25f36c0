// affmap_robot_client: uploads every view of a scene folder to an affmapd map, then prints the
// map's top liftable (or other) candidates as a table. A small example of the v1 HTTP API
// (docs/server-api.md) with cpp-httplib and nlohmann-json.
//
//   affmap_robot_client [--url URL] [--token TOKEN] [--ca-cert PEM] [--affordance A] [--limit N]
//                       SCENE_DIR MAP
// URL may be https:// (through the nginx proxy of deploy/nginx); --ca-cert names the CA bundle
// that signed its certificate when it is not a system-trusted one.
#include <httplib.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// Command-line settings.
struct Options {
  std::string url = "http://127.0.0.1:8080";
  std::string token;
  std::string ca_cert;  ///< CA bundle for an https URL with a private CA ("" system default)
  std::string affordance = "liftable";
  int limit = 10;
  fs::path scene_dir;
  std::string map;
};

/// One view of a scene: its file and the ScanMeta JSON sent with it.
struct View {
  std::string file;
  json meta;
};

constexpr int kMaxAttempts = 6;  ///< first try plus retries of a 503

const char* kUsage =
    "usage: affmap_robot_client [--url URL] [--token TOKEN] [--ca-cert PEM] [--affordance A] "
    "[--limit N] SCENE_DIR MAP\n"
    "  URL defaults to $AFFMAP_URL or http://127.0.0.1:8080, TOKEN to $AFFMAP_TOKEN\n";

/// Parses argv; nullopt (after printing why) when it is wrong.
std::optional<Options> ParseOptions(int argc, char** argv) {
  Options options;
  if (const char* url = std::getenv("AFFMAP_URL")) options.url = url;
  if (const char* token = std::getenv("AFFMAP_TOKEN")) options.token = token;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--url" && has_value)
      options.url = argv[++i];
    else if (arg == "--token" && has_value)
      options.token = argv[++i];
    else if (arg == "--ca-cert" && has_value)
      options.ca_cert = argv[++i];
    else if (arg == "--affordance" && has_value)
      options.affordance = argv[++i];
    else if (arg == "--limit" && has_value)
      options.limit = std::atoi(argv[++i]);
    else if (!arg.empty() && arg[0] != '-')
      positional.push_back(arg);
    else {
      std::fprintf(stderr, "affmap_robot_client: bad argument %s\n%s", arg.c_str(), kUsage);
      return std::nullopt;
    }
  }
  if (positional.size() != 2 || options.limit < 1) {
    std::fputs(kUsage, stderr);
    return std::nullopt;
  }
  options.scene_dir = positional[0];
  options.map = positional[1];
  return options;
}

/// The whole file as bytes; nullopt when it cannot be read.
std::optional<std::string> ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

/// The views of scene.json with their ScanMeta (sensor_pose, base_pose, name); the base pose
/// is the view's own, else the scene's robot_base_pose, else identity.
std::optional<std::vector<View>> ReadViews(const fs::path& scene_dir) {
  const auto text = ReadFile(scene_dir / "scene.json");
  if (!text) return std::nullopt;
  const json scene = json::parse(*text, nullptr, false);
  if (scene.is_discarded() || !scene.contains("views")) return std::nullopt;
  const json identity = {{"t", {0, 0, 0}}, {"q", {1, 0, 0, 0}}};
  const json base = scene.value("robot_base_pose", identity);
  const std::string scene_name = fs::absolute(scene_dir).lexically_normal().filename().string();
  std::vector<View> views;
  for (const json& entry : scene["views"]) {
    View view;
    view.file = entry.value("file", "");
    view.meta = {{"sensor_pose", entry.value("sensor_pose", identity)},
                 {"base_pose", entry.value("base_pose", base)},
                 {"name", scene_name + "/" + view.file}};
    views.push_back(view);
  }
  return views;
}

/// The server's error message of a failed answer, or the transport error.
std::string DescribeFailure(const httplib::Result& result) {
  if (!result) return "no answer: " + httplib::to_string(result.error());
  const json body = json::parse(result->body, nullptr, false);
  std::string message = result->body;
  if (!body.is_discarded() && body.contains("error")) {
    message = body["error"].value("code", "") + ": " + body["error"].value("message", "");
  }
  return "HTTP " + std::to_string(result->status) + " " + message;
}

/// Seconds a 503 asks the client to wait (Retry-After), 1 when absent or unreadable.
int RetryAfterSeconds(const httplib::Result& result) {
  const int seconds = std::atoi(result->get_header_value("Retry-After").c_str());
  return seconds > 0 ? seconds : 1;
}

/// POSTs one view as multipart (cloud + meta); the 201 answer, or nullopt after printing why.
std::optional<json> UploadView(httplib::Client& client, const Options& options, const View& view) {
  const auto cloud = ReadFile(options.scene_dir / view.file);
  if (!cloud) {
    std::fprintf(stderr, "affmap_robot_client: cannot read %s\n", view.file.c_str());
    return std::nullopt;
  }
  const httplib::MultipartFormDataItems parts = {
      {"cloud", *cloud, view.file, "application/octet-stream"},
      {"meta", view.meta.dump(), "", "application/json"}};
  const std::string path = "/v1/maps/" + options.map + "/scans";
  for (int attempt = 1; attempt <= kMaxAttempts; ++attempt) {
    httplib::Result result = client.Post(path.c_str(), parts);
    if (result && result->status == 201) return json::parse(result->body, nullptr, false);
    if (result && result->status == 503 && attempt < kMaxAttempts) {
      std::this_thread::sleep_for(std::chrono::seconds(RetryAfterSeconds(result)));
      continue;
    }
    std::fprintf(stderr, "affmap_robot_client: %s: %s\n", view.file.c_str(),
                 DescribeFailure(result).c_str());
    return std::nullopt;
  }
  return std::nullopt;
}

/// Uploads every view, printing one line each; false when one fails.
bool UploadViews(httplib::Client& client, const Options& options, const std::vector<View>& views) {
  for (const View& view : views) {
    const auto start = std::chrono::steady_clock::now();
    const auto answer = UploadView(client, options, view);
    if (!answer || answer->is_discarded()) return false;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("  %-12s -> scan %lld: %lld points, %lld segments (%.2f s)\n", view.file.c_str(),
                answer->value("id", 0LL), answer->value("num_points", 0LL),
                answer->value("num_segments", 0LL), seconds);
  }
  std::printf("%zu views uploaded\n", views.size());
  return true;
}

/// Prints the candidates answer as an aligned table.
void PrintCandidates(const json& answer) {
  std::printf("%-4s  %-7s  %-6s  %-5s  %-5s  %-5s  %s\n", "rank", "kind", "id", "p", "H", "score",
              "centroid x, y, z (map frame, m)");
  for (const json& c : answer.value("candidates", json::array())) {
    const json centroid = c.value("centroid", json::array({0, 0, 0}));
    std::printf("%-4d  %-7s  %-6lld  %.3f  %.3f  %.3f  %.2f, %.2f, %.2f\n", c.value("rank", 0),
                c.value("kind", "").c_str(), c.value("id", 0LL), c.value("probability", 0.0),
                c.value("entropy", 0.0), c.value("score", 0.0), centroid[0].get<double>(),
                centroid[1].get<double>(), centroid[2].get<double>());
  }
}

/// GETs and prints the top candidates; false on failure.
bool ShowCandidates(httplib::Client& client, const Options& options) {
  const std::string path = "/v1/maps/" + options.map +
                           "/candidates?affordance=" + options.affordance +
                           "&limit=" + std::to_string(options.limit);
  httplib::Result result = client.Get(path.c_str());
  if (!result || result->status != 200) {
    std::fprintf(stderr, "affmap_robot_client: candidates: %s\n", DescribeFailure(result).c_str());
    return false;
  }
  const json answer = json::parse(result->body, nullptr, false);
  if (answer.is_discarded()) return false;
  std::printf("\ntop %d %s candidates in map %s:\n", options.limit, options.affordance.c_str(),
              options.map.c_str());
  PrintCandidates(answer);
  return true;
}

}  // namespace

namespace {

/// The client proper; main() only adds a guard against malformed JSON answers.
int Run(int argc, char** argv) {
  const auto options = ParseOptions(argc, argv);
  if (!options) return 2;
  const auto views = ReadViews(options->scene_dir);
  if (!views) {
    std::fprintf(stderr, "affmap_robot_client: cannot read %s/scene.json\n",
                 options->scene_dir.c_str());
    return 2;
  }
  httplib::Client client(options->url);
  if (!client.is_valid()) {
    std::fprintf(stderr, "affmap_robot_client: bad URL %s\n", options->url.c_str());
    return 2;
  }
  client.set_read_timeout(120, 0);  // an upload waits for the pipeline and the queue
  client.set_write_timeout(60, 0);
  if (!options->token.empty()) client.set_bearer_token_auth(options->token.c_str());
  if (!options->ca_cert.empty()) client.set_ca_cert_path(options->ca_cert.c_str());
  std::printf("uploading %s to %s/v1/maps/%s\n", options->scene_dir.c_str(), options->url.c_str(),
              options->map.c_str());
  if (!UploadViews(client, *options, *views)) return 1;
  return ShowCandidates(client, *options) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const json::exception& error) {  // a field of an unexpected type in an answer
    std::fprintf(stderr, "affmap_robot_client: unexpected JSON: %s\n", error.what());
    return 1;
  }
}
