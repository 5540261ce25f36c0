#include <cmath>
#include <string>

#include "segmentation/segmentation.h"

namespace affmap {
namespace {

Status OutOfRange(const char* name, double value, const char* range) {
  return Status(ErrorCode::kInvalidValue, std::string("segmentation.") + name + " = " +
                                              std::to_string(value) + " is outside " + range);
}

}  // namespace

Status SegmentationConfig::Validate() const {
  if (grid_step_px < 1 || grid_step_px > 8)
    return OutOfRange("grid_step_px", grid_step_px, "[1, 8]");
  if (!(smoothness_angle_deg > 0 && smoothness_angle_deg < 90)) {
    return OutOfRange("smoothness_angle_deg", smoothness_angle_deg, "(0, 90)");
  }
  if (!(curvature_threshold > 0 && curvature_threshold <= 1)) {
    return OutOfRange("curvature_threshold", curvature_threshold, "(0, 1]");
  }
  if (!(neighbour_base_distance_m > 0 && neighbour_base_distance_m < 1)) {
    return OutOfRange("neighbour_base_distance_m", neighbour_base_distance_m, "(0, 1)");
  }
  if (!(neighbour_distance_per_depth2 >= 0 && neighbour_distance_per_depth2 < 1)) {
    return OutOfRange("neighbour_distance_per_depth2", neighbour_distance_per_depth2, "[0, 1)");
  }
  if (min_segment_points < 1) return OutOfRange("min_segment_points", min_segment_points, ">= 1");
  if (min_residual_points < 0)
    return OutOfRange("min_residual_points", min_residual_points, ">= 0");
  if (!(max_residual_radius_m >= 0 && max_residual_radius_m < 10)) {
    return OutOfRange("max_residual_radius_m", max_residual_radius_m, "[0, 10)");
  }
  if (unorganised_neighbours < 3 || unorganised_neighbours > 200) {
    return OutOfRange("unorganised_neighbours", unorganised_neighbours, "[3, 200]");
  }
  if (threads < 1 || threads > 16) return OutOfRange("threads", threads, "[1, 16]");
  return Status::Ok();
}

Result<Segmentation> SegmentCloud(const Cloud& cloud_sensor, const SegmentationConfig& config) {
  if (Status valid = config.Validate(); !valid.ok()) return valid;
  if (cloud_sensor.organised()) return SegmentOrganised(cloud_sensor, config);
  return SegmentWithPcl(cloud_sensor, config);
}

}  // namespace affmap
