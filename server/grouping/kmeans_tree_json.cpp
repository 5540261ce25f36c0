// KMeansTreeToJson.
#include <nlohmann/json.hpp>

#include "grouping/kmeans_tree.h"

namespace affmap {
namespace {

nlohmann::json LabelsToJson(const LabelProbabilities& probabilities) {
  nlohmann::json json = nlohmann::json::object();
  for (int l = 0; l < kNumLabels; ++l) json[std::string(kLabelNames[l])] = probabilities[l];
  return json;
}

nlohmann::json NodeToJson(const KMeansNode& node) {
  return {{"id", node.id},
          {"parent", node.parent},
          {"depth", node.depth},
          {"members", node.members},
          {"centroid", LabelsToJson(node.centroid)},
          {"entropy", node.entropy},
          {"children", node.children},
          {"leaf", node.children.empty()}};
}

}  // namespace

nlohmann::json KMeansTreeToJson(const KMeansTree& tree) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const KMeansNode& node : tree.nodes()) nodes.push_back(NodeToJson(node));
  return {{"entropy_form", EntropyFormName(tree.entropy_form())},
          {"depth", tree.Depth()},
          {"mean_entropy_per_depth", tree.MeanEntropyPerDepth()},
          {"nodes", std::move(nodes)}};
}

}  // namespace affmap
