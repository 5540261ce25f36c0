// Settings of the server's core (everything below HTTP): where data lives, which plugins and
// model to use, the pipeline, the map defaults and the upload queue.
#pragma once

#include <string>
#include <vector>

#include "cloud_io/cloud_decode.h"
#include "grouping/entropy.h"
#include "grouping/merge_types.h"
#include "map/occupancy_map.h"
#include "pipeline/view_pipeline.h"

namespace affmap {

/// The service's configuration; every field has a working default.
struct ServiceConfig {
  std::string data_dir = "./affmap-data";  ///< holds affmap.db; created when missing
  std::vector<std::string> plugin_dirs;     ///< searched for plugin libraries at start
  std::string model = "embedded";           ///< "embedded" or a model file to import at start
  PipelineConfig pipeline;
  OccupancyMapConfig map;  ///< defaults for new maps
  EntropyForm entropy_form = EntropyForm::kBernoulli;
  MergeOptions merge;
  DecodeLimits decode;     ///< limits on an uploaded cloud (points, bytes, header)
  int upload_workers = 1;  ///< pipeline runs at once
  int upload_queue = 8;    ///< uploads waiting beyond those running; more get 503
  int merge_sample_points = 256;  ///< points per segment kept for the multi-view merge
};

}  // namespace affmap
