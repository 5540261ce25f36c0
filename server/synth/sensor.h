// A simulated Kinect v1: casts one ray per pixel against the scene parts and applies the
// sensor's depth noise, quantisation and dropouts. Clouds come out organised, in the optical
// frame (z forward, x right, y down), with the object id of every return in the label field.
#pragma once

#include <cstdint>
#include <vector>

#include "core/cloud.h"
#include "core/pose.h"
#include "core/scene.h"
#include "synth/random.h"

namespace affmap::synth {

/// The Kinect v1 constants of the simulation.
struct KinectModel {
  double ray_jitter_px = 0.3;            ///< sigma of the ray's offset from the pixel centre
  double disparity_focal_px = 580.0;     ///< focal length of the disparity camera
  double baseline_m = 0.075;             ///< projector-camera baseline
  double disparity_step_px = 1.0 / 8.0;  ///< disparity quantum
  double min_depth_m = 0.5;              ///< returns nearer than this are NaN
  double max_depth_m = 4.5;              ///< returns farther than this are NaN
  double edge_dropout_fraction = 0.01;   ///< share of all pixels dropped, taken at depth edges
};

/// Axial noise sigma at depth z (Nguyen et al. 2012): 0.0012 + 0.0019 (z - 0.4)^2 m.
double AxialNoiseSigmaM(double depth_m);

/// The depth the sensor reports for a true depth: axial noise, disparity quantised to 1/8 px,
/// whole millimetres; NaN outside [min_depth_m, max_depth_m].
double SimulateKinectDepthM(double true_depth_m, const KinectModel& model, Random& random);

/// Renders one view of the objects seen from T_base_sensor. colour_seed picks the part colours
/// (the same for every view of a scene); noise_seed drives jitter, depth noise and dropouts.
Cloud RenderView(const std::vector<SceneObject>& objects, const Pose& T_base_sensor,
                 const Intrinsics& intrinsics, uint64_t colour_seed, uint64_t noise_seed,
                 const KinectModel& model = {});

}  // namespace affmap::synth
