// Keyword-level behaviour of SchemaSet::Validate on small schemas built in the test.
#include "schema_test_util.h"

namespace affmap::schema_test {
namespace {

/// A set of one schema, "t.schema.json", plus optional others.
SchemaSet Set(const json& schema, std::vector<std::pair<std::string, std::string>> others = {}) {
  others.emplace_back("t.schema.json", schema.dump());
  Result<SchemaSet> set = SchemaSet::FromTexts(others);
  EXPECT_TRUE(set.ok()) << set.status().ToString();
  return set.ok() ? std::move(set).value() : SchemaSet();
}

Status V(const SchemaSet& set, const json& value) { return set.Validate("t.schema.json", value); }

TEST(Keywords, IntegerAcceptsIntegralNumbersOnly) {
  SchemaSet set = Set({{"type", "integer"}});
  EXPECT_TRUE(Passes(V(set, 3)));
  EXPECT_TRUE(Passes(V(set, -7)));
  EXPECT_TRUE(Passes(V(set, 3.0))) << "2020-12: a number with a zero fraction is an integer";
  EXPECT_TRUE(FailsWith(V(set, 3.5), "(root): expected integer, got number"));
  EXPECT_TRUE(FailsWith(V(set, "3"), "(root): expected integer, got string"));
  EXPECT_TRUE(FailsWith(V(set, true), "(root): expected integer, got boolean"));
}

TEST(Keywords, NumberAcceptsIntegersAndFloats) {
  SchemaSet set = Set({{"type", "number"}});
  EXPECT_TRUE(Passes(V(set, 3)));
  EXPECT_TRUE(Passes(V(set, 3.5)));
  EXPECT_TRUE(FailsWith(V(set, nullptr), "(root): expected number, got null"));
  EXPECT_TRUE(FailsWith(V(set, json::array()), "(root): expected number, got array"));
}

TEST(Keywords, TypeArrayAcceptsAnyListedType) {
  SchemaSet set = Set({{"type", {"string", "null"}}});
  EXPECT_TRUE(Passes(V(set, "x")));
  EXPECT_TRUE(Passes(V(set, nullptr)));
  EXPECT_TRUE(FailsWith(V(set, 1), "(root): expected string or null, got integer"));
}

TEST(Keywords, EnumAndConst) {
  SchemaSet roles = Set({{"enum", {"read", "write", "admin"}}});
  EXPECT_TRUE(Passes(V(roles, "write")));
  EXPECT_TRUE(FailsWith(V(roles, "root"), "(root): must be one of read, write, admin"));
  EXPECT_TRUE(FailsWith(V(roles, 1), "(root): must be one of"));
  SchemaSet numbers = Set({{"enum", {1, 2.5, nullptr}}});
  EXPECT_TRUE(Passes(V(numbers, 1.0))) << "JSON equality compares numbers by value";
  EXPECT_TRUE(Passes(V(numbers, nullptr)));
  EXPECT_TRUE(FailsWith(V(numbers, 2), "(root): must be one of 1, 2.5, null"));
  SchemaSet train = Set({{"const", "train"}});
  EXPECT_TRUE(Passes(V(train, "train")));
  EXPECT_TRUE(FailsWith(V(train, "predict"), "(root): must be train"));
}

TEST(Keywords, MinimumMaximumAndTheirExclusiveForms) {
  SchemaSet inclusive = Set({{"minimum", 0.01}, {"maximum", 1}});
  EXPECT_TRUE(Passes(V(inclusive, 0.01)));
  EXPECT_TRUE(Passes(V(inclusive, 1)));
  EXPECT_TRUE(FailsWith(V(inclusive, 0.009), "(root): must be >= 0.01, got 0.009"));
  EXPECT_TRUE(FailsWith(V(inclusive, 1.5), "(root): must be <= 1, got 1.5"));
  EXPECT_TRUE(Passes(V(inclusive, "text"))) << "numeric keywords ignore other types";
  SchemaSet exclusive = Set({{"exclusiveMinimum", 0}, {"exclusiveMaximum", 10}});
  EXPECT_TRUE(Passes(V(exclusive, 0.001)));
  EXPECT_TRUE(FailsWith(V(exclusive, 0), "(root): must be > 0, got 0"));
  EXPECT_TRUE(FailsWith(V(exclusive, 10), "(root): must be < 10, got 10"));
}

TEST(Keywords, StringLengthsCountCodePoints) {
  SchemaSet set = Set({{"minLength", 2}, {"maxLength", 3}});
  EXPECT_TRUE(Passes(V(set, "ab")));
  EXPECT_TRUE(Passes(V(set, "\xc3\xa9\xc3\xa9\xc3\xa9"))) << "three code points, six bytes";
  EXPECT_TRUE(FailsWith(V(set, "a"), "(root): must be at least 2 characters long, got 1"));
  EXPECT_TRUE(FailsWith(V(set, "abcd"), "(root): must be at most 3 characters long, got 4"));
  EXPECT_TRUE(Passes(V(set, 12345))) << "string keywords ignore other types";
}

TEST(Keywords, PatternSearchesUnlessAnchored) {
  SchemaSet unanchored = Set({{"pattern", "[0-9]+"}});
  EXPECT_TRUE(Passes(V(unanchored, "abc123def")));
  EXPECT_TRUE(FailsWith(V(unanchored, "abc"), "(root): does not match pattern '[0-9]+'"));
  SchemaSet anchored = Set({{"pattern", "^[a-z]{1,4}$"}});
  EXPECT_TRUE(Passes(V(anchored, "abcd")));
  EXPECT_TRUE(FailsWith(V(anchored, "abcde"), "(root): does not match pattern"));
  EXPECT_TRUE(FailsWith(V(anchored, std::string(5000, 'a')), "(root): too long to match"));
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(Passes(V(anchored, "ab"))) << "cached regex reused";
}

TEST(Keywords, BrokenPatternIsASchemaError) {
  SchemaSet set = Set({{"pattern", "[unclosed"}});
  Status status = V(set, "x");
  EXPECT_EQ(status.code(), ErrorCode::kInternal) << status.ToString();
  EXPECT_NE(status.message().find("invalid pattern"), std::string::npos);
}

TEST(Keywords, ItemCountsAndItems) {
  SchemaSet exact = Set({{"type", "array"}, {"minItems", 4}, {"maxItems", 4}});
  EXPECT_TRUE(Passes(V(exact, {1, 2, 3, 4})));
  EXPECT_TRUE(FailsWith(V(exact, {1, 2, 3}), "(root): expected 4 items, got 3"));
  SchemaSet range = Set({{"minItems", 1}, {"maxItems", 2}, {"items", {{"type", "string"}}}});
  EXPECT_TRUE(FailsWith(V(range, json::array()), "(root): expected at least 1 items, got 0"));
  EXPECT_TRUE(FailsWith(V(range, {"a", "b", "c"}), "(root): expected at most 2 items, got 3"));
  EXPECT_TRUE(FailsWith(V(range, {"a", 2}), "[1]: expected string, got integer"));
}

TEST(Keywords, PrefixItemsThenItems) {
  SchemaSet set =
      Set({{"prefixItems", {{{"type", "string"}}, {{"type", "integer"}}}}, {"items", false}});
  EXPECT_TRUE(Passes(V(set, {"a", 1})));
  EXPECT_TRUE(Passes(V(set, {"a"})));
  EXPECT_TRUE(FailsWith(V(set, {"a", "b"}), "[1]: expected integer, got string"));
  EXPECT_TRUE(FailsWith(V(set, {"a", 1, 2}), "[2]: no value is allowed here"));
}

TEST(Keywords, RequiredAndProperties) {
  SchemaSet set =
      Set({{"type", "object"},
           {"properties",
            {{"a", {{"type", "object"}, {"properties", {{"b", {{"type", "integer"}}}}}}}}},
           {"required", {"a"}}});
  EXPECT_TRUE(Passes(V(set, {{"a", {{"b", 1}}}, {"other", true}})));
  EXPECT_TRUE(FailsWith(V(set, json::object()), "(root): missing required field 'a'"));
  EXPECT_TRUE(FailsWith(V(set, {{"a", {{"b", "x"}}}}), "a.b: expected integer, got string"));
  EXPECT_TRUE(FailsWith(V(set, json::array()), "(root): expected object, got array"));
}

TEST(Keywords, AdditionalPropertiesFalseNamesTheField) {
  SchemaSet set = Set({{"properties",
                        {{"limits",
                          {{"properties", {{"max_body_bytes", {{"type", "integer"}}}}},
                           {"additionalProperties", false}}}}},
                       {"additionalProperties", false}});
  EXPECT_TRUE(Passes(V(set, {{"limits", {{"max_body_bytes", 5}}}})));
  EXPECT_TRUE(FailsWith(V(set, {{"limits", {{"max_bodybytes", 5}}}}),
                        "limits: unknown field 'max_bodybytes'"));
  EXPECT_TRUE(FailsWith(V(set, {{"limit", 1}}), "(root): unknown field 'limit'"));
}

TEST(Keywords, AdditionalPropertiesSchemaChecksTheOthers) {
  SchemaSet set = Set({{"properties", {{"name", {{"type", "string"}}}}},
                       {"additionalProperties", {{"type", "number"}, {"minimum", 0}}}});
  EXPECT_TRUE(Passes(V(set, {{"name", "x"}, {"decode", 1.5}, {"segment", 3}})));
  EXPECT_TRUE(FailsWith(V(set, {{"name", "x"}, {"decode", "fast"}}),
                        "decode: expected number, got string"));
  EXPECT_TRUE(FailsWith(V(set, {{"decode", -1}}), "decode: must be >= 0, got -1"));
}

TEST(Keywords, OneOfNeedsExactlyOne) {
  SchemaSet set = Set({{"oneOf", {{{"type", "integer"}}, {{"minimum", 10}}}}});
  EXPECT_TRUE(Passes(V(set, 3))) << "integer only";
  EXPECT_TRUE(Passes(V(set, 10.5))) << "minimum only";
  EXPECT_TRUE(FailsWith(V(set, 12),
                        "(root): must match exactly one of the oneOf schemas, "
                        "matched 2"));
  // None matches: the one alternative whose type fits explains why.
  EXPECT_TRUE(FailsWith(V(set, 2.5), "(root): must be >= 10, got 2.5"));
  SchemaSet types = Set({{"oneOf", {{{"type", "integer"}}, {{"type", "string"}}}}});
  EXPECT_TRUE(FailsWith(V(types, true),
                        "(root): matches none of the oneOf schemas (expected "
                        "integer, got boolean; expected string, got boolean)"));
}

TEST(Keywords, OneOfReportsTheAlternativeThatGotFurthest) {
  SchemaSet set = Set(
      {{"oneOf",
        {{{"type", "object"}, {"properties", {{"q", {{"maxItems", 4}}}}}}, {{"type", "null"}}}}});
  EXPECT_TRUE(Passes(V(set, nullptr)));
  EXPECT_TRUE(FailsWith(V(set, {{"q", {1, 2, 3, 4, 5}}}), "q: expected at most 4 items, got 5"));
  Status status = V(set, 7);
  EXPECT_TRUE(FailsWith(status, "(root): matches none of the oneOf schemas"));
  EXPECT_NE(status.message().find("expected null, got integer"), std::string::npos);
}

TEST(Keywords, AnyOfAllOfNot) {
  SchemaSet any = Set({{"anyOf", {{{"required", {"maps"}}}, {{"required", {"seeds"}}}}}});
  EXPECT_TRUE(Passes(V(any, {{"maps", 1}, {"seeds", 2}})));
  EXPECT_TRUE(FailsWith(V(any, json::object()), "(root): matches none of the anyOf schemas"));
  SchemaSet all = Set({{"allOf", {{{"minimum", 0}}, {{"maximum", 1}}}}});
  EXPECT_TRUE(Passes(V(all, 0.5)));
  EXPECT_TRUE(FailsWith(V(all, 2), "(root): must be <= 1, got 2"));
  SchemaSet negated = Set({{"type", "string"}, {"not", {{"pattern", "\\.\\."}}}});
  EXPECT_TRUE(Passes(V(negated, "a.b")));
  EXPECT_TRUE(FailsWith(V(negated, "a..b"), "(root): must not match"));
}

TEST(Keywords, BooleanSchemas) {
  EXPECT_TRUE(Passes(V(Set(true), {{"anything", 1}})));
  EXPECT_TRUE(FailsWith(V(Set(false), 1), "(root): no value is allowed here"));
}

TEST(Keywords, LocalRef) {
  SchemaSet set =
      Set({{"$defs",
            {{"vec3", {{"type", "array"}, {"minItems", 3}, {"maxItems", 3}}},
             {"a/b", {{"type", "string"}}}}},
           {"properties", {{"t", {{"$ref", "#/$defs/vec3"}}}, {"s", {{"$ref", "#/$defs/a~1b"}}}}}});
  EXPECT_TRUE(Passes(V(set, {{"t", {1, 2, 3}}, {"s", "x"}})));
  EXPECT_TRUE(FailsWith(V(set, {{"t", {1, 2}}}), "t: expected 3 items, got 2"));
  EXPECT_TRUE(FailsWith(V(set, {{"s", 1}}), "s: expected string, got integer"));
}

TEST(Keywords, CrossFileRefByNameAndById) {
  json other = {{"$id", "https://example.test/v1/other.schema.json"},
                {"$defs",
                 {{"id", {{"type", "integer"}, {"minimum", 1}}},
                  {"pair", {{"type", "array"}, {"items", {{"$ref", "#/$defs/id"}}}}}}}};
  SchemaSet set = Set({{"properties",
                        {{"a", {{"$ref", "other.schema.json#/$defs/id"}}},
                         {"b", {{"$ref", "https://example.test/v1/other.schema.json#/$defs/id"}}},
                         {"c", {{"$ref", "other.schema.json#/$defs/pair"}}}}}},
                      {{"other.schema.json", other.dump()}});
  EXPECT_TRUE(Passes(V(set, {{"a", 1}, {"b", 2}, {"c", {3, 4}}})));
  EXPECT_TRUE(FailsWith(V(set, {{"a", 0}}), "a: must be >= 1, got 0"));
  EXPECT_TRUE(FailsWith(V(set, {{"b", "x"}}), "b: expected integer, got string"));
  // "#/$defs/id" inside other.schema.json resolves in other.schema.json, not in t.schema.json.
  EXPECT_TRUE(FailsWith(V(set, {{"c", {3, -4}}}), "c[1]: must be >= 1, got -4"));
  EXPECT_TRUE(Passes(set.Validate("other.schema.json#/$defs/id", 5)));
  EXPECT_TRUE(FailsWith(set.Validate("other.schema.json#/$defs/id", 0), "(root): must be >= 1"));
}

TEST(Keywords, RefSiblingsApplyToo) {
  SchemaSet set =
      Set({{"$defs", {{"list", {{"type", "array"}}}}}, {"$ref", "#/$defs/list"}, {"minItems", 1}});
  EXPECT_TRUE(Passes(V(set, {1})));
  EXPECT_TRUE(FailsWith(V(set, json::array()), "(root): expected at least 1 items"));
  EXPECT_TRUE(FailsWith(V(set, 1), "(root): expected array, got integer"));
}

TEST(Keywords, UnresolvableRefIsASchemaError) {
  Status status = V(Set({{"$ref", "missing.schema.json#/$defs/x"}}), 1);
  EXPECT_EQ(status.code(), ErrorCode::kInternal);
  EXPECT_NE(status.message().find("cannot resolve $ref 'missing.schema.json#/$defs/x'"),
            std::string::npos)
      << status.message();
}

TEST(Keywords, RefCyclesStopAtTheDepthLimit) {
  Status self = V(Set({{"$ref", "#"}}), 1);
  EXPECT_EQ(self.code(), ErrorCode::kInternal);
  EXPECT_NE(self.message().find("$ref cycle"), std::string::npos) << self.message();
  SchemaSet pair =
      Set({{"$ref", "b.schema.json"}}, {{"b.schema.json", R"({"$ref": "t.schema.json"})"}});
  EXPECT_EQ(V(pair, 1).code(), ErrorCode::kInternal);
}

TEST(Keywords, UnknownKeywordsAreIgnored) {
  SchemaSet set = Set({{"format", "date-time"}, {"x-whatever", {1, 2}}, {"description", "d"}});
  EXPECT_TRUE(Passes(V(set, "not a date")));
}

TEST(Paths, NestedPathsAndRootName) {
  SchemaSet set =
      Set({{"properties",
            {{"sensor_pose", {{"properties", {{"q", {{"type", "array"}, {"maxItems", 4}}}}}}},
             {"list", {{"items", {{"properties", {{"name", {{"type", "string"}}}}}}}}}}}});
  json value = {{"sensor_pose", {{"q", {1, 0, 0, 0, 0}}}}};
  EXPECT_TRUE(FailsWith(V(set, value), "sensor_pose.q: expected at most 4 items, got 5"));
  EXPECT_TRUE(FailsWith(set.Validate("t.schema.json", value, "meta"),
                        "meta.sensor_pose.q: expected at most 4 items, got 5"));
  json list = {{"list", {{{"name", "a"}}, {{"name", 2}}}}};
  EXPECT_TRUE(FailsWith(V(set, list), "list[1].name: expected string, got integer"));
  SchemaSet array = Set({{"items", {{"type", "integer"}}}});
  EXPECT_TRUE(FailsWith(array.Validate("t.schema.json", {1, "x"}, "ids"),
                        "ids[1]: expected integer, got string"));
  EXPECT_TRUE(FailsWith(Set({{"type", "object"}}).Validate("t.schema.json", 1, "body"),
                        "body: expected object, got integer"));
}

TEST(SchemaSetApi, UnknownSchemaIsNotFound) {
  Status status = SchemaSet::Embedded().Validate("nope.schema.json", json::object());
  EXPECT_EQ(status.code(), ErrorCode::kNotFound);
  EXPECT_EQ(SchemaSet::Embedded().Find("nope.schema.json"), nullptr);
  EXPECT_EQ(SchemaSet::Embedded().Find("common.schema.json#/$defs/nope"), nullptr);
  EXPECT_NE(SchemaSet::Embedded().Find("common.schema.json#/$defs/Segment"), nullptr);
}

TEST(SchemaSetApi, FromTextsRejectsBadInput) {
  Result<SchemaSet> broken = SchemaSet::FromTexts({{"a.schema.json", "{\"type\": "}});
  ASSERT_FALSE(broken.ok());
  EXPECT_EQ(broken.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(broken.status().message().rfind("a.schema.json: not valid JSON", 0), 0u)
      << broken.status().message();
  EXPECT_FALSE(SchemaSet::FromTexts({{"a.schema.json", "42"}}).ok());
  EXPECT_FALSE(SchemaSet::FromTexts({{"a.schema.json", "{}"}, {"a.schema.json", "{}"}}).ok());
  Result<SchemaSet> two =
      SchemaSet::FromTexts({{"b.schema.json", "{}"}, {"a.schema.json", "true"}});
  ASSERT_TRUE(two.ok());
  EXPECT_EQ(two->Names(), (std::vector<std::string>{"a.schema.json", "b.schema.json"}));
}

}  // namespace
}  // namespace affmap::schema_test
