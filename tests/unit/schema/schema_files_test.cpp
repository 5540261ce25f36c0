// The schema files themselves: they parse, look like draft 2020-12 schemas, are embedded
// unchanged, and every $ref in them resolves.
#include <algorithm>
#include <functional>
#include <set>

#include "schema/schema_refs.h"
#include "schema_test_util.h"

namespace affmap::schema_test {
namespace {

std::vector<std::string> SchemaFilesOnDisk() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(SchemaDir())) {
    std::string name = entry.path().filename().string();
    if (name.size() > 12 && name.substr(name.size() - 12) == ".schema.json") names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// Calls visit(ref) for every "$ref" string under node.
void ForEachRef(const json& node, const std::function<void(const std::string&)>& visit) {
  if (node.is_array()) {
    for (const json& element : node) ForEachRef(element, visit);
  } else if (node.is_object()) {
    for (const auto& [key, member] : node.items()) {
      if (key == "$ref" && member.is_string()) {
        visit(member.get<std::string>());
      } else {
        ForEachRef(member, visit);
      }
    }
  }
}

TEST(SchemaFiles, EveryFileParsesAndHasTheHeaderFields) {
  std::vector<std::string> names = SchemaFilesOnDisk();
  ASSERT_GE(names.size(), 20u);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    json schema = json::parse(ReadText(SchemaDir() / name), nullptr, false);
    ASSERT_FALSE(schema.is_discarded());
    ASSERT_TRUE(schema.is_object());
    EXPECT_EQ(schema.value("$schema", ""), "https://json-schema.org/draft/2020-12/schema");
    EXPECT_EQ(schema.value("$id", ""), "https://affmap.dev/schemas/v1/" + name);
    EXPECT_FALSE(schema.value("title", "").empty());
    EXPECT_FALSE(schema.value("description", "").empty());
    EXPECT_TRUE(schema.contains("type") || schema.contains("$defs") || schema.contains("$ref"));
  }
}

TEST(SchemaFiles, EmbeddedSetHoldsEveryFileUnchanged) {
  const SchemaSet& set = SchemaSet::Embedded();
  EXPECT_EQ(set.Names(), SchemaFilesOnDisk());
  for (const std::string& name : SchemaFilesOnDisk()) {
    SCOPED_TRACE(name);
    const json* embedded = set.Find(name);
    ASSERT_NE(embedded, nullptr);
    EXPECT_EQ(*embedded, json::parse(ReadText(SchemaDir() / name)));
    EXPECT_EQ(set.Find(embedded->value("$id", "")), embedded) << "found by $id";
  }
}

TEST(SchemaFiles, EveryRefResolves) {
  const SchemaSet& set = SchemaSet::Embedded();
  schema_internal::SchemaDocs docs;
  for (const std::string& name : set.Names()) docs.emplace_back(name, *set.Find(name));
  int refs = 0;
  for (size_t i = 0; i < docs.size(); ++i) {
    ForEachRef(docs[i].second, [&](const std::string& ref) {
      ++refs;
      EXPECT_NE(schema_internal::ResolveRef(docs, static_cast<int>(i), ref).schema, nullptr)
          << docs[i].first << ": " << ref;
    });
  }
  EXPECT_GT(refs, 100);
}

TEST(SchemaFiles, CommonDefinesTheSharedShapes) {
  const json* common = SchemaSet::Embedded().Find("common.schema.json");
  ASSERT_NE(common, nullptr);
  for (const char* name : {"pose", "vec3", "quaternion", "label_flags", "Labels", "probabilities",
                           "bbox", "error", "table2", "Segment", "Scan", "Map", "Object", "Job",
                           "Model", "Node", "map_name", "timestamp", "id"}) {
    EXPECT_TRUE(common->at("$defs").contains(name)) << name;
  }
}

TEST(SchemaFiles, RequestBodiesRejectUnknownFields) {
  for (const char* name : {"scan_meta.schema.json", "map_put.schema.json", "labels_put.schema.json",
                           "model_post.schema.json", "config.schema.json"}) {
    const json* schema = SchemaSet::Embedded().Find(name);
    ASSERT_NE(schema, nullptr) << name;
    EXPECT_EQ(schema->value("additionalProperties", true), false) << name;
    EXPECT_TRUE(FailsWith(Check(name, {{"surprise", 1}}), "(root): unknown field 'surprise'"))
        << name;
  }
}

/// Every object schema with properties under `node` closes them with additionalProperties.
void ExpectClosedObjects(const json& node, const std::string& where) {
  if (!node.is_object()) return;
  if (node.contains("properties")) {
    EXPECT_EQ(node.value("additionalProperties", true), false) << where;
    for (const auto& [key, member] : node.at("properties").items()) {
      ExpectClosedObjects(member, where + "." + key);
    }
  }
  if (node.contains("items")) ExpectClosedObjects(node.at("items"), where + "[]");
}

TEST(SchemaFiles, ConfigIsClosedAtEveryLevel) {
  const json* config = SchemaSet::Embedded().Find("config.schema.json");
  ASSERT_NE(config, nullptr);
  ExpectClosedObjects(*config, "config");
  for (const char* key : {"listen", "data_dir", "plugin_dirs", "model", "tokens", "limits", "map",
                          "entropy_form", "merge", "pipeline", "log_level"}) {
    EXPECT_TRUE(config->at("properties").contains(key)) << key;
  }
  EXPECT_FALSE(config->contains("required"));
}

}  // namespace
}  // namespace affmap::schema_test
