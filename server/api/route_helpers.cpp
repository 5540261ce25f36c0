#include "api/route_helpers.h"

#include <regex>

#include "schema/json_schema.h"

namespace affmap::api {

Status CheckMapName(const std::string& name) {
  static const std::regex kMapName("^[A-Za-z0-9][A-Za-z0-9_.-]{0,63}$");
  if (name.find("..") != std::string::npos || !std::regex_match(name, kMapName)) {
    return Status(ErrorCode::kInvalidArgument,
                  "invalid map name: use 1-64 letters, digits, '_', '.' or '-', starting with a "
                  "letter or digit, without '..'");
  }
  return Status::Ok();
}

bool MapFromPath(const httplib::Request& req, httplib::Response& res, std::string* map) {
  *map = req.matches[1];
  return !Failed(res, CheckMapName(*map));
}

Status ValidateAgainst(const char* schema_name, const nlohmann::json& value) {
  return SchemaSet::Embedded().Validate(schema_name, value);
}

Result<nlohmann::json> ReadJsonBody(const httplib::Request& req, const char* schema_name) {
  const std::string type = req.get_header_value("Content-Type");
  if (type.rfind("application/json", 0) != 0) {
    return Status(ErrorCode::kUnsupported, "the body must be application/json");
  }
  auto json = nlohmann::json::parse(req.body, nullptr, false);
  if (json.is_discarded()) return Status(ErrorCode::kInvalidArgument, "the body is not valid JSON");
  if (!json.is_object()) return Status(ErrorCode::kInvalidArgument, "the body must be a JSON object");
  if (schema_name != nullptr && *schema_name != '\0') {
    if (Status valid = ValidateAgainst(schema_name, json); !valid.ok()) return valid;
  }
  return json;
}

}  // namespace affmap::api
