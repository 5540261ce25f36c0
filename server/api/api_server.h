// affmapd's HTTP server: the v1 API over an AffmapService, with auth, request guards against
// the known weaknesses of cpp-httplib 0.11, metrics, and the dashboard's static files.
#pragma once

#include <chrono>
#include <memory>
#include <regex>
#include <vector>
#include <string>

#include "api/api_types.h"
#include "api/metrics.h"
#include "service/affmap_service.h"

namespace httplib {
class Server;
struct Request;
struct Response;
}  // namespace httplib

namespace affmap::api {

/// The server. Routes are registered at construction; Listen blocks until Stop.
class ApiServer {
 public:
  ApiServer(AffmapService& service, ApiConfig config);
  ~ApiServer();

  /// Binds host:port (port 0: any free port); kInvalidValue when it cannot.
  Status Bind(const std::string& host, int port);
  /// The bound port.
  int port() const { return port_; }
  /// Serves until Stop (blocks).
  void Serve();
  /// Stops listening; in-flight requests finish.
  void Stop();

 private:
  using Handler = std::function<void(const httplib::Request&, httplib::Response&)>;
  /// Registers a route: method, regex pattern, metric name, least role, handler.
  void Route(const char* method, const std::string& pattern, const std::string& name, Role role,
             Handler handler);
  void RegisterMapRoutes();
  void RegisterScanRoutes();
  void RegisterSegmentRoutes();
  void RegisterModelRoutes();
  void RegisterServiceRoutes();
  void SetUpGuards();
  /// Raises the bound socket's accept backlog to config_.listen_backlog.
  Status WidenBacklog();
  /// Ok, or writes 401/403 and returns false.
  bool Authorize(const httplib::Request& req, httplib::Response& res, Role needed,
                 std::string* who) const;
  std::string MetricsText() const;
  /// True when another method has a route matching the request's path (405, not 404).
  bool PathKnownForOtherMethod(const httplib::Request& req) const;

  AffmapService& service_;
  ApiConfig config_;
  std::unique_ptr<httplib::Server> http_;
  Metrics metrics_;
  std::vector<std::pair<std::string, std::regex>> patterns_;
  int port_ = 0;
  int listen_socket_ = -1;  ///< the bound socket, seen by the socket-options callback
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

/// The principal of a request (set by Route for the handler): token name or "anonymous".
const std::string& RequestPrincipal();

}  // namespace affmap::api
