// `affmap blockers --scenes DIR...`: why each push the labels block is blocked, by the rules of
// ../shared/spec/affordance-labels.md applied to the scenes' parts. One CSV line per (movable
// object, push direction) whose scene.json label is false, with the travel at which the push
// first meets a blocker.
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "core/scene.h"
#include "synth/labelling.h"

namespace affmap::cli {
namespace {

constexpr const char* kUsage = "affmap blockers --scenes DIR...";

/// "out of reach" and "class:id" of every blocker, those that apply joined by '+', or "none" when
/// the rules find the push free (the stored label disagrees with them).
std::string DescribeBlockers(const Scene& scene, const synth::PushBlockers& blockers) {
  std::string text = blockers.out_of_reach ? "out of reach" : "";
  for (int index : blockers.objects) {
    const SceneObject& object = scene.objects[static_cast<size_t>(index)];
    if (!text.empty()) text += "+";
    text += object.object_class + ":" + std::to_string(object.id);
  }
  return text.empty() ? "none" : text;
}

/// The travel (metres, two decimals) at which the push first meets a blocker; empty when no
/// object blocks it.
std::string DescribeContact(const synth::PushBlockers& blockers) {
  if (!std::isfinite(blockers.contact_m)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", blockers.contact_m);
  return text;
}

void PrintSceneBlockers(const Scene& scene) {
  const auto& objects = scene.objects;
  const synth::SupportGraph graph =
      synth::ComputeSupportGraph(objects, scene.profile.support_tolerance_m);
  for (size_t i = 0; i < objects.size(); ++i) {
    for (int label = kPushableForward; label <= kPushableRight; ++label) {
      if (objects[i].labels[label]) continue;
      const synth::PushBlockers blockers = synth::FindPushBlockers(
          objects, static_cast<int>(i), graph, synth::PushDirection(label), scene.profile);
      if (blockers.not_movable) break;  // static: never pushable, nothing to explain
      std::printf("%s,%u,%s,%s,%s,%s\n", scene.name.c_str(), objects[i].id,
                  objects[i].object_class.c_str(), std::string(kLabelNames[label]).c_str(),
                  DescribeBlockers(scene, blockers).c_str(), DescribeContact(blockers).c_str());
    }
  }
}

}  // namespace

int RunBlockers(const Args& args) {
  auto parsed = ParsedArgs::Parse(args, {"scenes"});
  if (!parsed.ok()) return UsageError("blockers", parsed.status().message(), kUsage);
  const std::vector<std::string> roots = parsed->values("scenes");
  if (roots.empty()) return UsageError("blockers", "--scenes needs at least one folder", kUsage);
  auto folders = FindSceneFolders({roots.begin(), roots.end()});
  if (!folders.ok()) return Failure("blockers", folders.status());
  std::vector<Scene> scenes;  // all read first: a bad scene leaves no partial output
  for (const auto& folder : *folders) {
    auto scene = LoadScene(folder);
    if (!scene.ok()) return Failure("blockers", scene.status());
    if (scene->objects.empty()) {
      return Failure("blockers", Status(ErrorCode::kInvalidValue,
                                        folder.string() + ": no labelled objects in scene.json"));
    }
    scenes.push_back(std::move(*scene));
  }
  std::printf("scene,object,class,label,blockers,contact_m\n");
  for (const Scene& scene : scenes) PrintSceneBlockers(scene);
  return 0;
}

}  // namespace affmap::cli
