#include "schema/openapi_bundle.h"

#include <map>
#include <set>

#include "schema/embedded_schemas.h"
#include "schema/json_schema.h"

namespace affmap::schema_internal {
namespace {

using nlohmann::json;

const char kComponentsPrefix[] = "#/components/schemas/";

std::string FileStem(const std::string& name) {
  size_t dot = name.find('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

/// Component names: one per document root, one per $defs entry.
struct ComponentNames {
  std::vector<std::string> roots;                        ///< by document index
  std::vector<std::map<std::string, std::string>> defs;  ///< by document index, then $defs name
};

ComponentNames NameComponents(const json& openapi, const SchemaDocs& schemas) {
  ComponentNames names;
  std::set<std::string> taken;
  const json* existing = ResolvePointer(openapi, "/components/schemas");
  if (existing != nullptr && existing->is_object()) {
    for (const auto& entry : existing->items()) taken.insert(entry.key());
  }
  for (const auto& [file, schema] : schemas) {
    std::string stem = FileStem(file);
    while (taken.count(stem) != 0) stem += "_file";
    taken.insert(stem);
    names.roots.push_back(stem);
  }
  for (size_t i = 0; i < schemas.size(); ++i) {
    names.defs.emplace_back();
    const json* defs = ResolvePointer(schemas[i].second, "/$defs");
    if (defs == nullptr || !defs->is_object()) continue;
    for (const auto& entry : defs->items()) {
      std::string name = entry.key();
      if (taken.count(name) != 0) name = names.roots[i] + "_" + entry.key();
      while (taken.count(name) != 0) name += "_def";
      taken.insert(name);
      names.defs[i][entry.key()] = name;
    }
  }
  return names;
}

/// The component reference for `ref` written in schemas[current] (-1: in the OpenAPI document
/// itself), or `ref` unchanged when it is local to the OpenAPI document or unknown.
std::string RewriteRef(const std::string& ref, int current, const SchemaDocs& schemas,
                       const ComponentNames& names) {
  RefParts parts = SplitRef(ref);
  int document = parts.document.empty() ? current : FindDocument(schemas, parts.document);
  if (document < 0) return ref;
  const std::string defs_prefix = "/$defs/";
  if (parts.fragment.compare(0, defs_prefix.size(), defs_prefix) == 0) {
    std::string rest = parts.fragment.substr(defs_prefix.size());
    size_t slash = rest.find('/');
    std::string def = rest.substr(0, slash);
    auto named = names.defs[document].find(def);
    if (named != names.defs[document].end()) {
      std::string tail = slash == std::string::npos ? "" : rest.substr(slash);
      return kComponentsPrefix + named->second + tail;
    }
  }
  return kComponentsPrefix + names.roots[document] + parts.fragment;
}

void RewriteRefs(json& node, int current, const SchemaDocs& schemas, const ComponentNames& names) {
  if (node.is_array()) {
    for (json& element : node) RewriteRefs(element, current, schemas, names);
    return;
  }
  if (!node.is_object()) return;
  for (auto& [key, member] : node.items()) {
    if (key == "$ref" && member.is_string()) {
      member = RewriteRef(member.get<std::string>(), current, schemas, names);
    } else {
      RewriteRefs(member, current, schemas, names);
    }
  }
}

/// A schema as a component: without the keywords that would change how its $refs resolve.
json AsComponent(const json& schema) {
  json copy = schema;
  if (copy.is_object()) {
    copy.erase("$schema");
    copy.erase("$id");
    copy.erase("$defs");
  }
  return copy;
}

void CollectUnresolved(const json& root, const json& node, std::vector<std::string>* out) {
  if (node.is_array()) {
    for (const json& element : node) CollectUnresolved(root, element, out);
    return;
  }
  if (!node.is_object()) return;
  for (const auto& [key, member] : node.items()) {
    if (key == "$ref" && member.is_string()) {
      const std::string& ref = member.get_ref<const std::string&>();
      if (ref.empty() || ref[0] != '#' || ResolvePointer(root, ref.substr(1)) == nullptr) {
        out->push_back(ref);
      }
    } else {
      CollectUnresolved(root, member, out);
    }
  }
}

}  // namespace

json BundleOpenApi(const json& openapi, const SchemaDocs& schemas) {
  json bundled = openapi;
  if (!bundled.is_object()) return bundled;
  ComponentNames names = NameComponents(openapi, schemas);
  RewriteRefs(bundled, -1, schemas, names);
  json& components = bundled["components"]["schemas"];
  if (!components.is_object()) components = json::object();
  for (size_t i = 0; i < schemas.size(); ++i) {
    const int document = static_cast<int>(i);
    json root = AsComponent(schemas[i].second);
    RewriteRefs(root, document, schemas, names);
    components[names.roots[i]] = std::move(root);
    for (const auto& [def, name] : names.defs[i]) {
      json component = AsComponent(schemas[i].second["$defs"][def]);
      RewriteRefs(component, document, schemas, names);
      components[name] = std::move(component);
    }
  }
  return bundled;
}

std::vector<std::string> UnresolvedLocalRefs(const json& document) {
  std::vector<std::string> unresolved;
  CollectUnresolved(document, document, &unresolved);
  return unresolved;
}

}  // namespace affmap::schema_internal

namespace affmap {

const nlohmann::json& OpenApiDocument() {
  static const nlohmann::json kDocument = [] {
    nlohmann::json openapi = nlohmann::json::object();
    for (const auto& [name, text] : schema_internal::EmbeddedSchemaTexts()) {
      if (name == "openapi.json") openapi = nlohmann::json::parse(text, nullptr, false);
    }
    // A broken file (the unit tests catch it) serves as an empty object, not a crash.
    if (openapi.is_discarded()) openapi = nlohmann::json::object();
    const SchemaSet& set = SchemaSet::Embedded();
    schema_internal::SchemaDocs schemas;
    for (const std::string& name : set.Names()) schemas.emplace_back(name, *set.Find(name));
    return schema_internal::BundleOpenApi(openapi, schemas);
  }();
  return kDocument;
}

}  // namespace affmap
