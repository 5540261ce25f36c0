#include "api/metrics.h"

#include <sstream>
#include <tuple>

namespace affmap::api {

void Metrics::Observe(const std::string& route, const std::string& method, int status,
                      double seconds) {
  std::lock_guard lock(mutex_);
  ++requests_[{route, method, status}];
  Histogram& h = latency_[{route, method}];
  for (size_t b = 0; b < kBucketsS.size(); ++b) {
    if (seconds <= kBucketsS[b]) ++h.buckets[b];
  }
  ++h.count;
  h.sum_s += seconds;
}

std::string Metrics::RenderRequests() const {
  std::lock_guard lock(mutex_);
  std::ostringstream out;
  out << "# HELP affmap_http_requests_total HTTP requests by route, method and status.\n"
      << "# TYPE affmap_http_requests_total counter\n";
  for (const auto& [key, count] : requests_) {
    const auto& [route, method, status] = key;
    out << "affmap_http_requests_total{route=\"" << route << "\",method=\"" << method
        << "\",status=\"" << status << "\"} " << count << "\n";
  }
  out << "# HELP affmap_http_request_duration_seconds Time to answer, by route and method.\n"
      << "# TYPE affmap_http_request_duration_seconds histogram\n";
  for (const auto& [key, h] : latency_) {
    const std::string labels = "route=\"" + key.first + "\",method=\"" + key.second + "\"";
    for (size_t b = 0; b < kBucketsS.size(); ++b) {
      out << "affmap_http_request_duration_seconds_bucket{" << labels << ",le=\"" << kBucketsS[b]
          << "\"} " << h.buckets[b] << "\n";
    }
    out << "affmap_http_request_duration_seconds_bucket{" << labels << ",le=\"+Inf\"} " << h.count
        << "\n";
    out << "affmap_http_request_duration_seconds_sum{" << labels << "} " << h.sum_s << "\n";
    out << "affmap_http_request_duration_seconds_count{" << labels << "} " << h.count << "\n";
  }
  return out.str();
}

}  // namespace affmap::api
