// affmapd: the affordance-mapping server.
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "api/api_server.h"
#include "app/daemon/daemon_config.h"
#include "core/allocator_tuning.h"
#include "service/affmap_service.h"

namespace {

const char* kUsage =
    "usage: affmapd [--config FILE] [--listen HOST:PORT] [--data-dir DIR] [--plugin-dir DIR]...\n";

std::string ExecutableDir(const char* argv0) {
  std::error_code error;
  auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) self = std::filesystem::absolute(argv0);
  return self.parent_path().string();
}

/// Blocks SIGTERM and SIGINT in every thread, so that one thread can wait for them.
sigset_t BlockShutdownSignals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return signals;
}

}  // namespace

int main(int argc, char** argv) {
  affmap::TuneAllocatorForFrames();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  std::signal(SIGPIPE, SIG_IGN);
  const sigset_t signals = BlockShutdownSignals();
  auto config = affmap::daemon::LoadDaemonConfig(args, ExecutableDir(argv[0]));
  if (!config.ok()) {
    std::fprintf(stderr, "affmapd: %s\n%s", config.status().ToString().c_str(), kUsage);
    return 2;
  }
  if (auto exposed = affmap::daemon::CheckExposure(*config); !exposed.ok()) {
    std::fprintf(stderr, "affmapd: %s\n", exposed.message().c_str());
    return 2;
  }
  auto service = affmap::AffmapService::Open(config->service);
  if (!service.ok()) {
    std::fprintf(stderr, "affmapd: cannot start: %s\n", service.status().ToString().c_str());
    return 1;
  }
  for (const auto& plugin : (*service)->Plugins()) {
    if (!plugin.loaded) std::fprintf(stderr, "affmapd: plugin skipped: %s\n", plugin.error.c_str());
  }
  for (const auto& warning : (*service)->Warnings()) std::fprintf(stderr, "affmapd: %s\n", warning.c_str());
  affmap::api::ApiServer server(**service, config->api);
  if (auto bound = server.Bind(config->host, config->port); !bound.ok()) {
    std::fprintf(stderr, "affmapd: %s\n", bound.message().c_str());
    return 1;
  }
  std::fprintf(stderr, "affmapd: serving http://%s:%d from %s\n", config->host.c_str(),
               server.port(), config->service.data_dir.c_str());
  std::thread waiter([&] {
    int received = 0;
    sigwait(&signals, &received);
    std::fprintf(stderr, "affmapd: signal %d: draining uploads\n", received);
    (*service)->Drain();
    server.Stop();
  });
  server.Serve();
  waiter.detach();
  (*service)->Drain();
  std::fprintf(stderr, "affmapd: stopped\n");
  return 0;
}
