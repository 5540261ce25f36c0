#include "scale_inputs.h"

#include <map>
#include <string>

#include "cloud_io/pcd_writer.h"
#include "synth/generator.h"

namespace affmap::bench {
namespace {

/// The office scene of seed 1 with one view, as `affmap synth --seeds 1-1 --views 1` makes it.
const Result<Scene>& OfficeScene() {
  static const Result<Scene> scene = synth::GenerateScene(1, 1, RobotProfile{});
  return scene;
}

/// The view rendered at width x height with the VGA field of view.
Result<Cloud> Render(int width, int height) {
  const Result<Scene>& scene = OfficeScene();
  if (!scene.ok()) return scene.status();
  Scene scaled = *scene;
  const double scale = width / 640.0;
  scaled.intrinsics = {
      width, height, 525.0 * scale, 525.0 * scale, (width - 1) / 2.0, (height - 1) / 2.0};
  auto clouds = synth::RenderViews(scaled);
  if (!clouds.ok()) return clouds.status();
  return std::move(clouds->front());
}

/// Rows [first_row, first_row + rows) of an organised cloud.
Cloud KeepRows(const Cloud& cloud, int first_row, int rows) {
  Cloud out;
  out.width = cloud.width;
  out.height = static_cast<uint32_t>(rows);
  const size_t begin = static_cast<size_t>(first_row) * cloud.width;
  const size_t end = begin + static_cast<size_t>(rows) * cloud.width;
  out.points.assign(cloud.points.begin() + begin, cloud.points.begin() + end);
  if (!cloud.rgb.empty()) out.rgb.assign(cloud.rgb.begin() + begin, cloud.rgb.begin() + end);
  if (!cloud.label.empty())
    out.label.assign(cloud.label.begin() + begin, cloud.label.begin() + end);
  return out;
}

Result<ScaleFrame> MakeFrame(const FrameSize& size) {
  const int render_height = size.width * 3 / 4;  // the VGA aspect ratio
  auto rendered = Render(size.width, render_height);
  if (!rendered.ok()) return rendered.status();
  Cloud cloud = size.height == render_height
                    ? std::move(rendered).value()
                    : KeepRows(*rendered, (render_height - size.height) / 2, size.height);
  if (Status valid = ValidateCloudShape(cloud); !valid.ok()) return valid;
  ScaleFrame frame;
  frame.bytes = EncodePcd(cloud, PcdEncoding::kBinary);
  frame.T_base_sensor = OfficeScene()->views.front().T_base_sensor;
  frame.profile = OfficeScene()->profile;
  frame.width = static_cast<int>(cloud.width);
  frame.height = static_cast<int>(cloud.height);
  for (const Eigen::Vector3f& p : cloud.points) frame.finite_points += IsFinitePoint(p) ? 1 : 0;
  return frame;
}

}  // namespace

const Result<ScaleFrame>& GetScaleFrame(const FrameSize& size) {
  static std::map<std::string, Result<ScaleFrame>> cache;
  auto it = cache.find(size.name);
  if (it == cache.end()) it = cache.emplace(size.name, MakeFrame(size)).first;
  return it->second;
}

}  // namespace affmap::bench
