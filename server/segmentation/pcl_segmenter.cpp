// Region growing with PCL (k-nearest-neighbour normals, pcl::RegionGrowing): the paper's method,
// used for unorganised clouds. Only finite points are handed to PCL (NaN breaks its k-d tree).
#include <pcl/features/normal_3d_omp.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>

#include <cmath>

#include "segmentation/segmentation.h"

namespace affmap {
namespace {

struct FiniteCloud {
  pcl::PointCloud<pcl::PointXYZ>::Ptr points{new pcl::PointCloud<pcl::PointXYZ>};
  std::vector<uint32_t> source_index;  ///< index in the input cloud of each finite point
};

FiniteCloud CollectFinite(const Cloud& cloud) {
  FiniteCloud finite;
  finite.points->reserve(cloud.size());
  for (uint32_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!IsFinitePoint(p)) continue;
    finite.points->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    finite.source_index.push_back(i);
  }
  return finite;
}

}  // namespace

Result<Segmentation> SegmentWithPcl(const Cloud& cloud, const SegmentationConfig& config) {
  if (Status valid = config.Validate(); !valid.ok()) return valid;
  FiniteCloud finite = CollectFinite(cloud);
  const int k = config.unorganised_neighbours;
  if (finite.points->size() <= static_cast<size_t>(k)) {
    // Too few points for k neighbours: a valid cloud with nothing to segment.
    Segmentation none;
    none.point_segment.assign(cloud.size(), -1);
    none.normals_sensor.assign(cloud.size(), Eigen::Vector3f::Constant(NAN));
    return none;
  }
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> estimator(2);
  estimator.setSearchMethod(tree);
  estimator.setInputCloud(finite.points);
  estimator.setKSearch(k);
  estimator.setViewPoint(0.f, 0.f, 0.f);
  estimator.compute(*normals);

  pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
  growing.setMinClusterSize(config.min_segment_points);
  growing.setMaxClusterSize(std::numeric_limits<int>::max());
  growing.setSearchMethod(tree);
  growing.setNumberOfNeighbours(k);
  growing.setInputCloud(finite.points);
  growing.setInputNormals(normals);
  growing.setSmoothnessThreshold(static_cast<float>(config.smoothness_angle_deg * M_PI / 180.0));
  growing.setCurvatureThreshold(static_cast<float>(config.curvature_threshold));
  std::vector<pcl::PointIndices> clusters;
  growing.extract(clusters);

  Segmentation out;
  out.point_segment.assign(cloud.size(), -1);
  out.normals_sensor.assign(cloud.size(), Eigen::Vector3f::Constant(std::nanf("")));
  for (size_t i = 0; i < normals->size(); ++i) {
    const pcl::Normal& n = (*normals)[i];
    out.normals_sensor[finite.source_index[i]] = Eigen::Vector3f(n.normal_x, n.normal_y, n.normal_z);
  }
  for (const auto& cluster : clusters) {
    const int32_t id = out.num_segments();
    std::vector<uint32_t> samples;
    samples.reserve(cluster.indices.size());
    for (int index : cluster.indices) {
      const uint32_t source = finite.source_index[index];
      out.point_segment[source] = id;
      samples.push_back(source);
    }
    out.segment_point_counts.push_back(static_cast<uint32_t>(samples.size()));
    out.segment_samples.push_back(std::move(samples));
  }
  return out;
}

}  // namespace affmap
