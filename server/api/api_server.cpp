#include "api/api_server.h"

#include <cstdio>
#include <regex>
#include <sys/socket.h>

#include <httplib.h>

#include "api/http_errors.h"
#include "api/request_guards.h"

namespace affmap::api {
namespace {

thread_local std::string t_principal = "anonymous";

/// Constant-time comparison, so that a token cannot be guessed byte by byte from timings.
bool SameToken(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

}  // namespace

const char* RoleName(Role role) {
  switch (role) {
    case Role::kNone: return "none";
    case Role::kRead: return "read";
    case Role::kWrite: return "write";
    case Role::kAdmin: return "admin";
  }
  return "none";
}

const std::string& RequestPrincipal() { return t_principal; }

ApiServer::ApiServer(AffmapService& service, ApiConfig config)
    : service_(service), config_(std::move(config)), http_(std::make_unique<httplib::Server>()) {
  const int threads = std::max(config_.http_threads, 2);
  http_->new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  http_->set_tcp_nodelay(true);
  // The library's default also sets SO_REUSEPORT, which lets a second server bind the same
  // port and take half of its connections: allow only quick restarts.
  // The callback sees only the listening socket; it is kept so that Bind can widen the
  // library's fixed accept backlog of 5, which drops connections under a fleet's bursts.
  http_->set_socket_options([this](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, reinterpret_cast<const void*>(&yes), sizeof(yes));
    listen_socket_ = sock;
  });
  const auto timeout_us = static_cast<time_t>(config_.request_timeout_s * 1e6);
  http_->set_read_timeout(timeout_us / 1000000, timeout_us % 1000000);
  http_->set_write_timeout(timeout_us / 1000000, timeout_us % 1000000);
  http_->set_keep_alive_timeout(10);
  http_->set_payload_max_length(config_.max_body_bytes);
  SetUpGuards();
  RegisterMapRoutes();
  RegisterScanRoutes();
  RegisterSegmentRoutes();
  RegisterModelRoutes();
  RegisterServiceRoutes();
  if (!config_.web_dir.empty()) http_->set_mount_point("/", config_.web_dir);
}

ApiServer::~ApiServer() { Stop(); }

void ApiServer::SetUpGuards() {
  http_->set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    const GuardVerdict verdict = CheckRequest(req, config_);
    if (verdict.http_status == 0) return httplib::Server::HandlerResponse::Unhandled;
    WriteError(res, verdict.http_status, verdict.message);
    res.set_header("Connection", "close");
    metrics_.Observe("guard", req.method, verdict.http_status, 0);
    return httplib::Server::HandlerResponse::Handled;
  });
  http_->set_exception_handler([](const httplib::Request&, httplib::Response& res,
                                  std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "affmapd: unhandled exception: %s\n", e.what());
    } catch (...) {
      std::fprintf(stderr, "affmapd: unhandled exception\n");
    }
    res.headers.clear();
    WriteError(res, 500, "internal error (see the server log)");
  });
  http_->set_error_handler(httplib::Server::HandlerWithResponse(
      [this](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    const int status = res.status == 404 && PathKnownForOtherMethod(req) ? 405 : res.status;
    WriteError(res, status,
               status == 404   ? "no such resource: " + req.path
               : status == 405 ? req.method + " is not allowed on " + req.path
                               : std::string("request refused"));
    return httplib::Server::HandlerResponse::Handled;
  }));
}

bool ApiServer::PathKnownForOtherMethod(const httplib::Request& req) const {
  for (const auto& [method, pattern] : patterns_) {
    if (method != req.method && std::regex_match(req.path, pattern)) return true;
  }
  return false;
}

bool ApiServer::Authorize(const httplib::Request& req, httplib::Response& res, Role needed,
                          std::string* who) const {
  *who = "anonymous";
  if (config_.tokens.empty() || needed == Role::kNone) return true;
  const std::string header = req.get_header_value("Authorization");
  const std::string prefix = "Bearer ";
  if (header.rfind(prefix, 0) != 0) {
    WriteError(res, 401, "this server needs 'Authorization: Bearer <token>'");
    res.set_header("WWW-Authenticate", "Bearer");
    return false;
  }
  const std::string presented = header.substr(prefix.size());
  const Token* match = nullptr;
  for (const Token& token : config_.tokens) {
    if (SameToken(token.token, presented)) match = &token;
  }
  if (match == nullptr) {
    WriteError(res, 401, "unknown token");
    res.set_header("WWW-Authenticate", "Bearer error=\"invalid_token\"");
    return false;
  }
  if (static_cast<int>(match->role) < static_cast<int>(needed)) {
    WriteError(res, 403, std::string("this needs the ") + RoleName(needed) + " role; the token has " +
                             RoleName(match->role));
    return false;
  }
  *who = match->name.empty() ? RoleName(match->role) : match->name;
  return true;
}

void ApiServer::Route(const char* method, const std::string& pattern, const std::string& name,
                      Role role, Handler handler) {
  auto wrapped = [this, name, role, handler, method = std::string(method)](
                     const httplib::Request& req, httplib::Response& res) {
    const auto start = std::chrono::steady_clock::now();
    std::string who;
    if (Authorize(req, res, role, &who)) {
      t_principal = who;
      try {
        handler(req, res);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "affmapd: %s %s: %s\n", req.method.c_str(), req.path.c_str(), e.what());
        res.headers.clear();
        WriteError(res, 500, "internal error (see the server log)");
      }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    metrics_.Observe(name, method, res.status, seconds);
  };
  const std::string m = method;
  if (m == "GET") http_->Get(pattern, wrapped);
  if (m == "POST") http_->Post(pattern, wrapped);
  if (m == "PUT") http_->Put(pattern, wrapped);
  if (m == "DELETE") http_->Delete(pattern, wrapped);
  patterns_.emplace_back(m, std::regex(pattern));
}

Status ApiServer::Bind(const std::string& host, int port) {
  if (port == 0) {
    port_ = http_->bind_to_any_port(host);
    if (port_ <= 0) return Status(ErrorCode::kInvalidValue, "cannot bind " + host + " to a free port");
    return WidenBacklog();
  }
  if (!http_->bind_to_port(host, port)) {
    return Status(ErrorCode::kInvalidValue,
                  "cannot listen on " + host + ":" + std::to_string(port) +
                      " (in use, or not an address of this machine)");
  }
  port_ = port;
  return WidenBacklog();
}

Status ApiServer::WidenBacklog() {
  // listen() on a listening socket only changes its backlog (the kernel caps it at somaxconn).
  if (listen_socket_ < 0 || ::listen(listen_socket_, config_.listen_backlog) != 0) {
    return Status(ErrorCode::kInvalidValue, "cannot set the accept backlog to " +
                                                std::to_string(config_.listen_backlog));
  }
  return Status::Ok();
}

void ApiServer::Serve() { http_->listen_after_bind(); }

void ApiServer::Stop() {
  if (http_) http_->stop();
}

}  // namespace affmap::api
