// The affmapd server as a child process of a test: a fresh temp data dir, start on a free
// loopback port (learnt from the "serving" line on stderr), SIGTERM or kill -9, restart.
#pragma once

#include <httplib.h>
#include <sys/types.h>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace affmap::itest {

/// How to start the server.
struct ServerOptions {
  std::string config_json;               ///< written to a file and passed as --config ("" none)
  std::string listen = "127.0.0.1:0";    ///< --listen
  std::vector<std::string> plugin_dirs;  ///< one --plugin-dir each (none: the default folder)
  std::vector<std::string> extra_args;   ///< appended as they are
};

/// Outcome of a start: serving, or why not (with the server's stderr).
struct StartResult {
  bool serving = false;
  std::string message;
};

/// The affmapd path: $AFFMAPD_BIN, else the build's affmapd.
std::string ServerBinary();
/// The built-in plugin folder: $AFFMAP_PLUGIN_DIR, else <dir of $AFFMAPD_BIN>/../plugins, else
/// the build's plugin folder.
std::string BuiltinPluginDir();
/// The broken test plugins: $AFFMAP_TEST_PLUGIN_DIR, else the build's test-plugins folder,
/// else <dir of $AFFMAPD_BIN>/../test-plugins.
std::string TestPluginDir();

/// One affmapd child process and its temp folders (removed on destruction).
class ServerProcess {
 public:
  /// Makes a fresh temp root holding data/ (the data dir) and, later, the config file.
  ServerProcess();
  /// Kills a running server (SIGKILL) and removes the temp root.
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  /// Starts affmapd on the data dir and waits (up to 60 s) for the "serving" line, then for
  /// GET /healthz to answer 200. On failure the child is stopped and the message holds stderr.
  StartResult Start(const ServerOptions& options);
  /// Starts again with the options of the last Start, on the same data dir.
  StartResult Restart();
  /// SIGTERM and wait up to 60 s: the exit code, 128 + signal when killed by a signal, or -1
  /// when it had to be killed after the timeout.
  int Stop();
  /// SIGKILL and wait.
  void Kill();
  /// Waits up to timeout_s for a child that exits by itself; exit code as for Stop, -1 timeout.
  int WaitForExit(double timeout_s);

  bool running() const { return pid_ > 0; }
  /// True while the child runs; reaps it (and records its exit code) when it has died.
  bool Alive();
  /// The exit code of the last child that ended (as for Stop), -1 when none ended yet.
  int last_exit_code() const { return last_exit_code_; }
  int port() const { return port_; }
  /// The --data-dir folder.
  const std::string& data_dir() const { return data_dir_; }
  /// The temp root that holds data_dir (to check nothing escaped the data dir).
  const std::string& root_dir() const { return root_dir_; }
  /// Everything the server wrote to stderr so far.
  std::string StderrText() const;
  /// A client of this server with generous timeouts.
  std::unique_ptr<httplib::Client> Client() const;

 private:
  StartResult Launch();
  void ReadStderr(int fd);
  int Reap(double timeout_s);

  std::string root_dir_;
  std::string data_dir_;
  ServerOptions options_;
  pid_t pid_ = -1;
  int port_ = 0;
  int last_exit_code_ = -1;
  std::thread reader_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::string stderr_text_;
  bool stderr_closed_ = false;
};

}  // namespace affmap::itest
