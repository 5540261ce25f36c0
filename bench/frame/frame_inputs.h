// The frames bench_frame measures: the bytes of a 640 x 480 view file, held in memory, and the
// pose of the sensor that took it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/pose.h"
#include "core/scene.h"
#include "core/status.h"

namespace affmap::bench {

/// The frames measured.
enum class InputId {
  kOffice1,    ///< ../shared/data/real/office1.pcd, a Kinect office scan (no pose stored)
  kSynthetic,  ///< ../shared/data/synthetic-office/scene_0001/view0.pcd with its scene.json pose
};

/// Short name used in benchmark names: "office1" or "synthetic".
const char* InputName(InputId id);

/// One frame: its file's bytes and where its sensor was.
struct FrameInput {
  std::filesystem::path path;
  std::vector<uint8_t> bytes;  ///< the whole file, read once
  Pose T_base_sensor;
  RobotProfile profile;
};

/// The pose used for office1: a head camera 1.3 m above the base origin, looking forward
/// (base +x) and pitched 30 degrees down.
Pose HeadCameraPose();

/// Reads the input on first use and keeps it; an error naming the missing or bad file otherwise.
const Result<FrameInput>& GetInput(InputId id);

}  // namespace affmap::bench
