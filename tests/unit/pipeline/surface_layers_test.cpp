// Known answers of the slab search's surface map (plugins/features_context/occupancy_grid.h) on
// hand-placed cells: layers on both sides of the 64-layer word boundary, above the 128 layers it
// holds, an object's own surfaces and cells that are not surfaces.
#include <gtest/gtest.h>

#include <vector>

#include "features_context/occupancy_grid.h"

namespace affmap::plugins {
namespace {

/// One voxel of segment s at cell (x, y, z).
SegmentVoxel Voxel(uint32_t s, int x, int y, int z) {
  return SegmentVoxel{Eigen::Vector3i(x, y, z), Eigen::Vector3f::Zero(), s};
}

/// Segment 0 (object 1) is a surface at layer 0, segment 1 (object 2) at layers 63, 64 and 130
/// of columns x = 1, 2 and 3, segment 2 (object 3) fills x = 4 but is not a surface.
class SurfaceLayersTest : public ::testing::Test {
 protected:
  SurfaceLayersTest()
      : grid_({Voxel(0, 0, 0, 0), Voxel(1, 1, 0, 63), Voxel(1, 2, 0, 64), Voxel(1, 3, 0, 130),
               Voxel(2, 4, 0, 5), Voxel(2, 4, 0, 64)}),
        layers_(grid_, {true, true, false}, {1, 2, 3}) {}

  OccupancyGrid grid_;
  SurfaceLayers layers_;
};

TEST_F(SurfaceLayersTest, ALayerIsFoundOnEitherSideOfTheWordBoundary) {
  EXPECT_TRUE(layers_.MayHold(1, 0, 63, 63, 1));
  EXPECT_TRUE(layers_.MayHold(1, 0, 60, 64, 1));
  EXPECT_TRUE(layers_.MayHold(1, 0, -5, 63, 1)) << "from below the lowest surface";
  EXPECT_FALSE(layers_.MayHold(1, 0, 0, 62, 1));
  EXPECT_FALSE(layers_.MayHold(1, 0, 64, 127, 1));
  EXPECT_TRUE(layers_.MayHold(2, 0, 64, 64, 1));
  EXPECT_TRUE(layers_.MayHold(2, 0, 63, 64, 1));
  EXPECT_FALSE(layers_.MayHold(2, 0, 0, 63, 1));
  EXPECT_FALSE(layers_.MayHold(2, 0, 65, 127, 1));
}

TEST_F(SurfaceLayersTest, LayersAboveTheMapAreAssumedHeld) {
  EXPECT_TRUE(layers_.MayHold(3, 0, 128, 140, 1));
  EXPECT_FALSE(layers_.MayHold(3, 0, 0, 127, 1)) << "nothing of column 3 inside the map";
}

TEST_F(SurfaceLayersTest, OwnSurfacesOtherSegmentsAndEmptyColumnsHoldNothing) {
  EXPECT_FALSE(layers_.MayHold(1, 0, 0, 127, 2)) << "the object's own surface";
  EXPECT_TRUE(layers_.MayHold(0, 0, 0, 0, 2));
  EXPECT_FALSE(layers_.MayHold(0, 0, 0, 0, 1));
  EXPECT_FALSE(layers_.MayHold(4, 0, 0, 127, 1)) << "segment 2 is no surface";
  EXPECT_FALSE(layers_.MayHold(9, 9, 0, 127, 1)) << "outside the surfaces' extent";
  EXPECT_FALSE(SurfaceLayers().MayHold(0, 0, 0, 127, 1)) << "no surfaces at all";
}

}  // namespace
}  // namespace affmap::plugins
