// The OpenAPI document: its source file, the self-contained document OpenApiDocument() serves,
// and that it covers every endpoint of docs/server-api.md.
#include <regex>
#include <set>

#include "response_examples.h"
#include "schema/openapi_bundle.h"
#include "schema_test_util.h"

namespace affmap::schema_test {
namespace {

using schema_internal::UnresolvedLocalRefs;

/// (method, path) of every endpoint named in docs/server-api.md, e.g. ("get", "/v1/maps").
std::set<std::pair<std::string, std::string>> ContractEndpoints() {
  std::string text = ReadText(std::filesystem::path(AFFMAP_SOURCE_DIR) / "docs/server-api.md");
  std::regex endpoint("`(GET|PUT|POST|DELETE|PATCH) (/[^` ?]*)");
  std::set<std::pair<std::string, std::string>> endpoints;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), endpoint);
       it != std::sregex_iterator(); ++it) {
    std::string method = (*it)[1];
    for (char& c : method) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    endpoints.emplace(method, (*it)[2]);
  }
  return endpoints;
}

const json& Operation(const json& document, const std::string& path, const std::string& method) {
  return document.at("paths").at(path).at(method);
}

TEST(OpenApi, SourceFileParsesAndItsFileRefsResolve) {
  json source = json::parse(ReadText(SchemaDir() / "openapi.json"), nullptr, false);
  ASSERT_FALSE(source.is_discarded());
  EXPECT_EQ(source.value("openapi", ""), "3.1.0");
  std::vector<std::string> unresolved = UnresolvedLocalRefs(source);
  ASSERT_FALSE(unresolved.empty()) << "the source refers to the schema files";
  for (const std::string& ref : unresolved) {
    EXPECT_NE(SchemaSet::Embedded().Find(ref), nullptr) << ref;
  }
}

TEST(OpenApi, ServedDocumentIsSelfContained) {
  const json& document = OpenApiDocument();
  EXPECT_EQ(document.value("openapi", ""), "3.1.0");
  EXPECT_EQ(UnresolvedLocalRefs(document), std::vector<std::string>{});
  const json& schemas = document.at("components").at("schemas");
  for (const char* name : {"Segment", "Scan", "Map", "Object", "Job", "Model", "Node", "pose",
                           "error", "table2", "scan_meta", "config", "segments_list"}) {
    EXPECT_TRUE(schemas.contains(name)) << name;
  }
  for (const auto& [name, schema] : schemas.items()) {
    EXPECT_FALSE(schema.contains("$id")) << name << " would rebase its $refs";
    EXPECT_FALSE(schema.contains("$defs")) << name;
  }
  EXPECT_EQ(document.dump().find(".schema.json#"), std::string::npos);
}

TEST(OpenApi, EveryContractEndpointIsDocumented) {
  const json& document = OpenApiDocument();
  auto endpoints = ContractEndpoints();
  EXPECT_GE(endpoints.size(), 29u);
  for (const auto& [method, path] : endpoints) {
    ASSERT_TRUE(document.at("paths").contains(path)) << path;
    EXPECT_TRUE(document["paths"][path].contains(method)) << method << " " << path;
  }
  size_t operations = 0;
  for (const auto& [path, item] : document.at("paths").items()) {
    for (const auto& [key, op] : item.items()) {
      if (key == "parameters") continue;
      ++operations;
      EXPECT_EQ(endpoints.count({key, path}), 1u)
          << key << " " << path << " is not in the contract";
    }
  }
  EXPECT_EQ(operations, endpoints.size());
}

/// The parameter, following a "#/components/parameters/..." reference.
const json& Deref(const json& document, const json& parameter) {
  if (!parameter.contains("$ref")) return parameter;
  return document.at(json::json_pointer(parameter.at("$ref").get<std::string>().substr(1)));
}

TEST(OpenApi, PathTemplatesDeclareTheirParameters) {
  const json& document = OpenApiDocument();
  std::regex variable("\\{([a-z_]+)\\}");
  for (const auto& [path, item] : document.at("paths").items()) {
    for (const auto& [method, op] : item.items()) {
      if (method == "parameters") continue;
      std::set<std::string> declared;
      for (const json* list : {&item, &op}) {
        if (!list->contains("parameters")) continue;
        for (const json& parameter : list->at("parameters")) {
          const json& resolved = Deref(document, parameter);
          if (resolved.at("in") == "path") {
            EXPECT_TRUE(resolved.value("required", false)) << path;
            declared.insert(resolved.at("name").get<std::string>());
          }
        }
      }
      std::set<std::string> used;
      for (auto it = std::sregex_iterator(path.begin(), path.end(), variable);
           it != std::sregex_iterator(); ++it) {
        used.insert((*it)[1]);
      }
      EXPECT_EQ(declared, used) << method << " " << path;
    }
  }
}

TEST(OpenApi, ResponsesErrorsAndSecurity) {
  const json& document = OpenApiDocument();
  EXPECT_EQ(document.at("components").at("securitySchemes").at("bearer").value("scheme", ""),
            "bearer");
  EXPECT_EQ(document.at("security"), json::parse(R"([{"bearer": []}])"));
  for (const auto& [path, item] : document.at("paths").items()) {
    for (const auto& [method, op] : item.items()) {
      if (method == "parameters") continue;
      SCOPED_TRACE(method + " " + path);
      const json& responses = op.at("responses");
      bool has_success = false;
      for (const auto& [code, response] : responses.items()) has_success |= code[0] == '2';
      EXPECT_TRUE(has_success);
      EXPECT_TRUE(responses.contains("500"));
      if (path.rfind("/v1/", 0) == 0) {
        ASSERT_TRUE(responses.contains("401"));
        const json& unauthorized = Deref(document, responses.at("401"));
        EXPECT_EQ(unauthorized.at("content").at("application/json").at("schema").at("$ref"),
                  "#/components/schemas/error");
        EXPECT_FALSE(op.contains("security")) << "uses the document's bearer security";
      } else {
        EXPECT_EQ(op.at("security"), json::array()) << "open without a token";
      }
    }
  }
  const json& busy = document.at("components").at("responses").at("Busy");
  EXPECT_TRUE(busy.at("headers").contains("Retry-After"));
  EXPECT_TRUE(Operation(document, "/v1/maps/{map}/scans", "post").at("responses").contains("503"));
}

TEST(OpenApi, ScanUploadIsMultipartWithCloudAndMeta) {
  const json& document = OpenApiDocument();
  const json& body = Operation(document, "/v1/maps/{map}/scans", "post").at("requestBody");
  const json& schema = body.at("content").at("multipart/form-data").at("schema");
  EXPECT_EQ(schema.at("properties").at("cloud").value("format", ""), "binary");
  EXPECT_EQ(schema.at("properties").at("meta").at("$ref"), "#/components/schemas/scan_meta");
  EXPECT_EQ(schema.at("required"), json::parse(R"(["cloud", "meta"])"));
  const json& created =
      Operation(document, "/v1/maps/{map}/scans", "post").at("responses").at("201");
  EXPECT_TRUE(created.at("headers").contains("Location"));
}

TEST(OpenApi, OperationsUseTheContractSchemas) {
  const json& document = OpenApiDocument();
  auto response_ref = [&](const std::string& path, const std::string& method,
                          const std::string& code) {
    return Operation(document, path, method)
        .at("responses")
        .at(code)
        .at("content")
        .at("application/json")
        .at("schema")
        .at("$ref")
        .get<std::string>();
  };
  const std::string p = "#/components/schemas/";
  EXPECT_EQ(response_ref("/v1/maps/{map}", "put", "201"), p + "Map");
  EXPECT_EQ(response_ref("/v1/maps/{map}/scans/{id}", "get", "200"), p + "Scan");
  EXPECT_EQ(response_ref("/v1/maps/{map}/segments", "get", "200"), p + "segments_list");
  EXPECT_EQ(response_ref("/v1/jobs/{id}", "get", "200"), p + "Job");
  EXPECT_EQ(response_ref("/v1/models", "post", "202"), p + "job_accepted");
  auto request_ref = [&](const std::string& path, const std::string& method) {
    return Operation(document, path, method)
        .at("requestBody")
        .at("content")
        .at("application/json")
        .at("schema")
        .at("$ref")
        .get<std::string>();
  };
  EXPECT_EQ(request_ref("/v1/maps/{map}", "put"), p + "map_put");
  EXPECT_EQ(request_ref("/v1/maps/{map}/segments/{id}/labels", "put"), p + "labels_put");
  EXPECT_EQ(request_ref("/v1/models", "post"), p + "model_post");
}

/// The bundled components validate exactly as the files do.
TEST(OpenApi, BundledComponentsValidateLikeTheFiles) {
  Result<SchemaSet> bundled = SchemaSet::FromTexts({{"openapi.json", OpenApiDocument().dump()}});
  ASSERT_TRUE(bundled.ok()) << bundled.status().ToString();
  const std::string common = "common.schema.json#/$defs/";
  for (const ResponseCase& test : ResponseCases()) {
    std::string component = test.schema.rfind(common, 0) == 0
                                ? test.schema.substr(common.size())
                                : test.schema.substr(0, test.schema.find('.'));
    std::string name = "openapi.json#/components/schemas/" + component;
    SCOPED_TRACE(name);
    json edited = test.valid;
    json::json_pointer pointer(test.pointer);
    if (test.erase) {
      edited[pointer.parent_pointer()].erase(pointer.back());
    } else {
      edited[pointer] = test.bad_value;
    }
    EXPECT_TRUE(Passes(bundled->Validate(name, test.valid)));
    EXPECT_EQ(bundled->Validate(name, edited).message(), Check(test.schema, edited).message());
  }
}

TEST(OpenApiBundle, CollidingNamesAreRenamedAndRefsFollow) {
  schema_internal::SchemaDocs docs = {
      {"a.schema.json", json::parse(R"({"$id": "https://x.test/a.schema.json",
          "$defs": {"b": {"type": "integer"}, "self": {"$ref": "#/$defs/b"}},
          "properties": {"x": {"$ref": "#/$defs/b"}, "y": {"$ref": "b.schema.json"}}})")},
      {"b.schema.json", json::parse(R"({"type": "string", "$defs": {"self": {"const": 1}}})")},
  };
  json openapi = json::parse(R"({"openapi": "3.1.0",
      "components": {"schemas": {"a": {"type": "null"}}},
      "paths": {"/p": {"get": {"responses": {"200": {"description": "d", "content":
          {"application/json": {"schema": {"$ref": "a.schema.json#/$defs/self"}}}}}}}}})");
  json bundled = schema_internal::BundleOpenApi(openapi, docs);
  EXPECT_EQ(UnresolvedLocalRefs(bundled), std::vector<std::string>{});
  const json& schemas = bundled.at("components").at("schemas");
  EXPECT_EQ(schemas.at("a"), json::parse(R"({"type": "null"})")) << "existing entries stay";
  // Roots first: the file a becomes a_file (a was taken), b stays b; then $defs: a's b
  // becomes a_file_b (b was taken), a's self stays self, b's self becomes b_self.
  EXPECT_EQ(schemas.at("b"), json::parse(R"({"type": "string"})"));
  EXPECT_EQ(schemas.at("a_file").at("properties").at("x").at("$ref"),
            "#/components/schemas/a_file_b");
  EXPECT_EQ(schemas.at("a_file").at("properties").at("y").at("$ref"), "#/components/schemas/b");
  EXPECT_EQ(schemas.at("a_file_b"), json::parse(R"({"type": "integer"})"));
  EXPECT_EQ(schemas.at("self").at("$ref"), "#/components/schemas/a_file_b");
  EXPECT_EQ(schemas.at("b_self"), json::parse(R"({"const": 1})"));
  EXPECT_EQ(bundled.at("paths")
                .at("/p")
                .at("get")
                .at("responses")
                .at("200")
                .at("content")
                .at("application/json")
                .at("schema")
                .at("$ref"),
            "#/components/schemas/self");
  EXPECT_FALSE(schemas.at("a_file").contains("$id"));
}

}  // namespace
}  // namespace affmap::schema_test
