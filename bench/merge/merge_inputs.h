// Synthetic inputs of bench_merge: n segments of a scene-like layout, as the server hands them
// to the multi-view merge (about 50 sample points each, in the map frame, with label vectors).
#pragma once

#include <cstdint>
#include <vector>

#include "grouping/merge_types.h"

namespace affmap::bench {

/// Sample points per segment (the server keeps about this many per segment for the merge).
inline constexpr int kPointsPerSegment = 50;
/// Segments per view for n >= 1,000; smaller n use n / 4 so that there are still 4 views.
inline constexpr int kSegmentsPerView = 250;
/// Distance between neighbouring objects on the floor grid, metres (jittered by +-0.2 m).
inline constexpr double kObjectSpacingM = 1.0;

/// The views of one layout and what a correct merge must find.
struct MergeScene {
  std::vector<MergeView> views;
  int num_segments = 0;
  int num_objects = 0;      ///< boxes on the floor; each is one merged object
  double floor_side_m = 0;  ///< the square floor the boxes stand on
};

/// Segments per view for a layout of n segments: min(250, max(1, n / 4)).
int SegmentsPerView(int num_segments);

/// A layout of num_segments segments (a multiple of SegmentsPerView). Boxes 0.2-0.5 m wide and
/// 0.1-0.8 m high stand on a square floor grid, 1 m apart (so the floor grows with n). View v
/// sees the window of boxes [v s / 2, v s / 2 + s) with s = SegmentsPerView, so consecutive
/// views overlap by half and most boxes are seen twice, each time as a fresh sample of 50
/// points on its top and front faces (3 mm noise). Each box takes one of six label prototypes
/// (some within the 0.7 similarity of each other, some not), each sighting adds +-0.05 noise.
/// The same arguments always give the same layout.
MergeScene MakeMergeScene(int num_segments, uint64_t seed = 1);

}  // namespace affmap::bench
