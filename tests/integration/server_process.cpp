#include "server_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace affmap::itest {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kStartTimeoutS = 60;
constexpr char kServingMarker[] = "affmapd: serving http://";

std::string EnvOr(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? std::string(value) : fallback;
}

std::string MakeTempRoot() {
  const std::string base = EnvOr("TMPDIR", "/tmp");
  std::string pattern = base + "/affmap-itest-XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) return base + "/affmap-itest-failed";
  return pattern;
}

/// The port of "affmapd: serving http://HOST:PORT from DIR", or 0.
int ParsePort(const std::string& text, size_t from) {
  const size_t start = text.find(kServingMarker, from);
  if (start == std::string::npos) return 0;
  const size_t end = text.find(" from ", start);
  const size_t colon = text.rfind(':', end);
  if (end == std::string::npos || colon == std::string::npos || colon < start) return 0;
  return std::atoi(text.substr(colon + 1, end - colon - 1).c_str());
}

int DecodeWaitStatus(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

std::string ServerBinary() { return EnvOr("AFFMAPD_BIN", AFFMAPD_BIN_DEFAULT); }

std::string BuiltinPluginDir() {
  if (const char* dir = std::getenv("AFFMAP_PLUGIN_DIR"); dir != nullptr && *dir) return dir;
  if (const char* bin = std::getenv("AFFMAPD_BIN"); bin != nullptr && *bin) {
    return (fs::path(bin).parent_path().parent_path() / "plugins").string();
  }
  return AFFMAP_BUILTIN_PLUGIN_DIR;
}

std::string TestPluginDir() {
  if (const char* dir = std::getenv("AFFMAP_TEST_PLUGIN_DIR"); dir != nullptr && *dir) return dir;
  if (fs::exists(fs::path(AFFMAP_TEST_PLUGIN_DIR) / "good_features.so")) {
    return AFFMAP_TEST_PLUGIN_DIR;
  }
  if (const char* bin = std::getenv("AFFMAPD_BIN"); bin != nullptr && *bin) {
    return (fs::path(bin).parent_path().parent_path() / "test-plugins").string();
  }
  return AFFMAP_TEST_PLUGIN_DIR;
}

ServerProcess::ServerProcess() : root_dir_(MakeTempRoot()) {
  data_dir_ = root_dir_ + "/data";
  std::error_code ignored;
  fs::create_directories(data_dir_, ignored);
}

ServerProcess::~ServerProcess() {
  if (running()) Kill();
  if (reader_.joinable()) reader_.join();
  std::error_code ignored;
  fs::remove_all(root_dir_, ignored);
}

StartResult ServerProcess::Start(const ServerOptions& options) {
  options_ = options;
  return Launch();
}

StartResult ServerProcess::Restart() { return Launch(); }

StartResult ServerProcess::Launch() {
  if (running()) return {false, "already running"};
  if (reader_.joinable()) reader_.join();
  std::vector<std::string> args = {ServerBinary(), "--listen", options_.listen, "--data-dir",
                                   data_dir_};
  if (!options_.config_json.empty()) {
    const std::string config_path = root_dir_ + "/config.json";
    std::ofstream(config_path) << options_.config_json;
    args.insert(args.end(), {"--config", config_path});
  }
  for (const auto& dir : options_.plugin_dirs) args.insert(args.end(), {"--plugin-dir", dir});
  args.insert(args.end(), options_.extra_args.begin(), options_.extra_args.end());
  std::vector<char*> argv;
  for (auto& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);

  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return {false, "pipe failed"};
  size_t log_start = 0;
  {
    std::lock_guard lock(mutex_);
    stderr_text_ += stderr_text_.empty() ? "" : "\n--- restart ---\n";
    log_start = stderr_text_.size();
    stderr_closed_ = false;
  }
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    dup2(fds[1], 2);
    const int null_fd = open("/dev/null", O_WRONLY);
    if (null_fd >= 0) dup2(null_fd, 1);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(fds[1]);
  if (pid < 0) {
    close(fds[0]);
    return {false, "fork failed"};
  }
  pid_ = pid;
  reader_ = std::thread([this, fd = fds[0]] { ReadStderr(fd); });

  std::unique_lock lock(mutex_);
  const bool ready = changed_.wait_for(lock, std::chrono::duration<double>(kStartTimeoutS), [&] {
    return ParsePort(stderr_text_, log_start) > 0 || stderr_closed_;
  });
  port_ = ParsePort(stderr_text_, log_start);
  lock.unlock();
  if (!ready || port_ == 0) {
    const int code = ready ? WaitForExit(10) : Stop();
    return {false, "affmapd did not serve (" + std::string(ready ? "exit " : "timeout; exit ") +
                       std::to_string(code) + "); args:" +
                       [&] {
                         std::string all;
                         for (const auto& a : args) all += " " + a;
                         return all;
                       }() +
                       "\nstderr:\n" + StderrText()};
  }
  auto client = Client();
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (Clock::now() < deadline) {
    auto res = client->Get("/healthz");
    if (res && res->status == 200) return {true, ""};
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  Stop();
  return {false, "GET /healthz never answered 200\nstderr:\n" + StderrText()};
}

void ServerProcess::ReadStderr(int fd) {
  char buffer[4096];
  while (true) {
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    std::lock_guard lock(mutex_);
    stderr_text_.append(buffer, static_cast<size_t>(n));
    changed_.notify_all();
  }
  close(fd);
  std::lock_guard lock(mutex_);
  stderr_closed_ = true;
  changed_.notify_all();
}

int ServerProcess::Reap(double timeout_s) {
  if (pid_ <= 0) return -1;
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (true) {
    int status = 0;
    const pid_t done = waitpid(pid_, &status, WNOHANG);
    if (done == pid_) {
      pid_ = -1;
      if (reader_.joinable()) reader_.join();
      last_exit_code_ = DecodeWaitStatus(status);
      return last_exit_code_;
    }
    if (done < 0 || Clock::now() >= deadline) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

bool ServerProcess::Alive() {
  if (pid_ <= 0) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) != pid_) return true;
  pid_ = -1;
  if (reader_.joinable()) reader_.join();
  last_exit_code_ = DecodeWaitStatus(status);
  return false;
}

int ServerProcess::Stop() {
  if (pid_ <= 0) return -1;
  kill(pid_, SIGTERM);
  const int code = Reap(kStartTimeoutS);
  if (code == -1 && pid_ > 0) Kill();
  return code;
}

void ServerProcess::Kill() {
  if (pid_ <= 0) return;
  kill(pid_, SIGKILL);
  Reap(kStartTimeoutS);
}

int ServerProcess::WaitForExit(double timeout_s) { return Reap(timeout_s); }

std::string ServerProcess::StderrText() const {
  std::lock_guard lock(mutex_);
  return stderr_text_;
}

std::unique_ptr<httplib::Client> ServerProcess::Client() const {
  auto client = std::make_unique<httplib::Client>("127.0.0.1", port_);
  client->set_connection_timeout(10, 0);
  client->set_read_timeout(120, 0);
  client->set_write_timeout(60, 0);
  return client;
}

}  // namespace affmap::itest
