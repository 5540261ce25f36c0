// One affmapd per test suite: started in SetUpTestSuite, stopped (expecting exit 0) in
// TearDownTestSuite; tests fail with the server's stderr when it could not start.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "server_process.h"

namespace affmap::itest {

/// A server shared by the tests of one suite.
class SuiteServer {
 public:
  /// Starts it; false (and error() says why, with stderr) when it does not serve.
  bool Start(const ServerOptions& options);
  /// SIGTERM; a failure when the exit code is not 0.
  void Stop();
  /// The process, or nullptr when it never started.
  ServerProcess* get() const { return process_.get(); }
  /// Why it is not running ("" when it is).
  const std::string& error() const { return error_; }
  /// True when serving; when the server has died, error() says how, with its stderr.
  bool ok();

 private:
  std::unique_ptr<ServerProcess> process_;
  std::string error_;
};

/// The message when the affmapd binary is missing ("" when it is there).
std::string MissingBinaryMessage();

/// In a test body: fails the test unless the suite server serves.
#define AFFMAP_REQUIRE_SERVER(suite_server)                                            \
  do {                                                                                 \
    if (!(suite_server).ok()) GTEST_FAIL() << "no server: " << (suite_server).error(); \
  } while (0)

}  // namespace affmap::itest
