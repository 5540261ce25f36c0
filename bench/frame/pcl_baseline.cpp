#include "pcl_baseline.h"

#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/filter.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>

#include <cmath>

namespace affmap::bench {

struct PclBaseline::State {
  using Tree = pcl::search::KdTree<pcl::PointXYZ>;
  pcl::PointCloud<pcl::PointXYZ>::Ptr input{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::PointXYZ>::Ptr finite{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::Normal>::Ptr normals{new pcl::PointCloud<pcl::Normal>};
  std::vector<pcl::PointIndices> clusters;

  void Normals(const Tree::Ptr& tree) {
    pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> estimator(kNormalThreads);
    estimator.setSearchMethod(tree);
    estimator.setInputCloud(finite);
    estimator.setKSearch(kNormalNeighbours);
    estimator.compute(*normals);
  }

  size_t Grow(const Tree::Ptr& tree) {
    pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
    growing.setMinClusterSize(kMinCluster);
    growing.setMaxClusterSize(kMaxCluster);
    growing.setSearchMethod(tree);
    growing.setNumberOfNeighbours(kGrowNeighbours);
    growing.setInputCloud(finite);
    growing.setInputNormals(normals);
    growing.setSmoothnessThreshold(static_cast<float>(kSmoothnessDeg / 180.0 * M_PI));
    growing.setCurvatureThreshold(static_cast<float>(kCurvature));
    clusters.clear();
    growing.extract(clusters);
    return clusters.size();
  }
};

PclBaseline::PclBaseline(const Cloud& cloud) : state_(std::make_unique<State>()) {
  pcl::PointCloud<pcl::PointXYZ>& input = *state_->input;
  input.resize(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    input[i] = pcl::PointXYZ(p.x(), p.y(), p.z());
  }
  input.width = cloud.width;
  input.height = cloud.height;
  input.is_dense = false;
}

PclBaseline::~PclBaseline() = default;

size_t PclBaseline::RemoveNaN() {
  pcl::Indices kept;
  pcl::removeNaNFromPointCloud(*state_->input, *state_->finite, kept);
  return state_->finite->size();
}

void PclBaseline::EstimateNormals() { state_->Normals(std::make_shared<State::Tree>()); }

size_t PclBaseline::GrowRegions() { return state_->Grow(std::make_shared<State::Tree>()); }

size_t PclBaseline::RunFrame() {
  RemoveNaN();
  auto tree = std::make_shared<State::Tree>();
  state_->Normals(tree);
  return state_->Grow(tree);
}

}  // namespace affmap::bench
