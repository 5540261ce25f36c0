// Colour features (the paper's first future-work item), per segment, from the points' 0x00RRGGBB
// colours scaled to [0, 1]: mean and standard deviation of r, g, b; mean HSV saturation and
// value; the mean hue as a unit vector weighted by saturation (hue_cos, hue_sin, so that red at
// 0 and 360 degrees agree); has_color is 0 and every other feature 0 when the cloud has no colour
// (or it is all black, as where a sensor had no colour).
#include <algorithm>
#include <array>
#include <cmath>

#include "feature_plugin.h"

namespace affmap::plugins {
namespace {

struct Hsv {
  float hue_rad, saturation, value;
};

Hsv ToHsv(float r, float g, float b) {
  const float max = std::max({r, g, b}), min = std::min({r, g, b});
  const float delta = max - min;
  float hue = 0.f;
  if (delta > 1e-6f) {
    if (max == r) hue = std::fmod((g - b) / delta + 6.f, 6.f);
    else if (max == g) hue = (b - r) / delta + 2.f;
    else hue = (r - g) / delta + 4.f;
  }
  return {hue * static_cast<float>(M_PI / 3), max > 0 ? delta / max : 0.f, max};
}

class ColorFeatures {
 public:
  explicit ColorFeatures(const std::string&) {}

  const std::vector<std::string>& names() const { return names_; }

  void Compute(const affmap_segmented_view& view, float* out) const {
    for (size_t s = 0; s < view.num_segments; ++s) WriteRow(view, s, out + s * names_.size());
  }

 private:
  void WriteRow(const affmap_segmented_view& view, size_t segment, float* row) const {
    std::fill(row, row + names_.size(), 0.f);
    if (view.rgb == nullptr) return;
    std::array<double, 3> sum{}, sum2{};
    double saturation = 0, value = 0, hue_cos = 0, hue_sin = 0;
    int count = 0;
    for (uint32_t i = view.segment_offsets[segment]; i < view.segment_offsets[segment + 1]; ++i) {
      const uint32_t c = view.rgb[view.segment_points[i]] & 0xFFFFFFu;
      if (c == 0) continue;  // black: no colour
      const float rgb[3] = {((c >> 16) & 255) / 255.f, ((c >> 8) & 255) / 255.f, (c & 255) / 255.f};
      for (int k = 0; k < 3; ++k) {
        sum[k] += rgb[k];
        sum2[k] += rgb[k] * rgb[k];
      }
      const Hsv hsv = ToHsv(rgb[0], rgb[1], rgb[2]);
      saturation += hsv.saturation;
      value += hsv.value;
      hue_cos += hsv.saturation * std::cos(hsv.hue_rad);
      hue_sin += hsv.saturation * std::sin(hsv.hue_rad);
      ++count;
    }
    if (count == 0) return;
    for (int k = 0; k < 3; ++k) {
      const double mean = sum[k] / count;
      row[k] = static_cast<float>(mean);
      row[3 + k] = static_cast<float>(std::sqrt(std::max(0.0, sum2[k] / count - mean * mean)));
    }
    row[6] = static_cast<float>(saturation / count);
    row[7] = static_cast<float>(value / count);
    row[8] = static_cast<float>(hue_cos / count);
    row[9] = static_cast<float>(hue_sin / count);
    row[10] = 1.f;
  }

  std::vector<std::string> names_ = {"color_r_mean", "color_g_mean", "color_b_mean",
                                     "color_r_std",  "color_g_std",  "color_b_std",
                                     "color_saturation_mean", "color_value_mean",
                                     "color_hue_cos", "color_hue_sin", "has_color"};
};

}  // namespace
}  // namespace affmap::plugins

AFFMAP_DEFINE_FEATURE_PLUGIN(features_color, "1.0.0", affmap::plugins::ColorFeatures)
