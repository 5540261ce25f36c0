// Prometheus metrics of the HTTP layer: requests and latency histograms by route and status.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <utility>

namespace affmap::api {

/// Request counters and latency histograms, rendered in the Prometheus text format.
class Metrics {
 public:
  /// Upper bounds of the latency buckets, seconds.
  static constexpr std::array<double, 12> kBucketsS = {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025,
                                                       0.05,   0.1,   0.25,   0.5,   1.0,  5.0};
  /// Counts one request of a route (its pattern name) with its status and duration.
  void Observe(const std::string& route, const std::string& method, int status, double seconds);
  /// The request metrics as Prometheus text (HELP and TYPE lines included).
  std::string RenderRequests() const;

 private:
  struct Histogram {
    std::array<uint64_t, kBucketsS.size()> buckets{};
    uint64_t count = 0;
    double sum_s = 0;
  };
  mutable std::mutex mutex_;
  std::map<std::tuple<std::string, std::string, int>, uint64_t> requests_;
  std::map<std::pair<std::string, std::string>, Histogram> latency_;
};

}  // namespace affmap::api
