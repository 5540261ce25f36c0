#include "suite_server.h"

#include "http_util.h"

namespace affmap::itest {

std::string MissingBinaryMessage() {
  const std::string path = ServerBinary();
  if (FileExists(path)) return "";
  return "affmapd not found at " + path + " (build it, or set AFFMAPD_BIN)";
}

bool SuiteServer::Start(const ServerOptions& options) {
  error_ = MissingBinaryMessage();
  if (!error_.empty()) return false;
  process_ = std::make_unique<ServerProcess>();
  const StartResult started = process_->Start(options);
  if (!started.serving) error_ = started.message;
  return started.serving;
}

bool SuiteServer::ok() {
  if (!process_) return false;
  if (process_->Alive()) return true;
  if (error_.empty()) {
    error_ = "affmapd died during an earlier test (exit code " +
             std::to_string(process_->last_exit_code()) + ", 128 + N: signal N); stderr:\n" +
             process_->StderrText();
  }
  return false;
}

void SuiteServer::Stop() {
  if (!process_) return;
  if (!ok()) {
    ADD_FAILURE() << error_;
  } else {
    const int code = process_->Stop();
    EXPECT_EQ(code, 0) << "affmapd did not exit 0 on SIGTERM; stderr:\n" << process_->StderrText();
  }
  process_.reset();
}

}  // namespace affmap::itest
