#include "cloud_io/pcd_roles.h"

#include <algorithm>
#include <optional>
#include <string_view>

namespace affmap::cloud_io_internal {
namespace {

std::optional<FieldRole> NamedRole(std::string_view name) {
  if (name == "x") return FieldRole::kX;
  if (name == "y") return FieldRole::kY;
  if (name == "z") return FieldRole::kZ;
  if (name == "rgb") return FieldRole::kRgb;
  if (name == "rgba") return FieldRole::kRgba;
  if (name == "label") return FieldRole::kLabel;
  if (name == "normal_x") return FieldRole::kNormalX;
  if (name == "normal_y") return FieldRole::kNormalY;
  if (name == "normal_z") return FieldRole::kNormalZ;
  return std::nullopt;
}

bool IsCoordinate(FieldRole role) {
  return role == FieldRole::kX || role == FieldRole::kY || role == FieldRole::kZ;
}

bool IsNormal(FieldRole role) {
  return role == FieldRole::kNormalX || role == FieldRole::kNormalY || role == FieldRole::kNormalZ;
}

/// Why a recognised field cannot be read, or empty when it can.
std::optional<std::string> UnreadableReason(const PcdField& field, FieldRole role) {
  if (field.count != 1) return "COUNT " + std::to_string(field.count);
  if ((role == FieldRole::kRgb || role == FieldRole::kRgba) && field.size_bytes != 4) {
    return "SIZE " + std::to_string(field.size_bytes) + " (colour needs 4 bytes)";
  }
  if (role == FieldRole::kLabel && field.type_letter == 'F') return "TYPE F (labels are integers)";
  return std::nullopt;
}

size_t CountRole(const std::vector<FieldRole>& roles, bool (*matches)(FieldRole)) {
  size_t count = 0;
  for (FieldRole role : roles) count += matches(role) ? 1 : 0;
  return count;
}

std::string FieldNames(const PcdHeader& header) {
  std::string names;
  for (const PcdField& field : header.fields) names += (names.empty() ? "" : " ") + field.name;
  return names;
}

/// Drops normals unless all three are there, and rgba when rgb is read.
void DropIncompleteRoles(std::vector<FieldRole>& roles, std::vector<std::string>& warnings) {
  const size_t normals = CountRole(roles, IsNormal);
  if (normals > 0 && normals < 3) warnings.push_back("normals skipped: not all of normal_x y z");
  bool has_rgb = false;
  for (FieldRole role : roles) has_rgb = has_rgb || role == FieldRole::kRgb;
  for (FieldRole& role : roles) {
    if ((IsNormal(role) && normals < 3) || (role == FieldRole::kRgba && has_rgb)) {
      role = FieldRole::kSkipped;
    }
  }
}

}  // namespace

Result<std::vector<FieldRole>> AssignPcdFieldRoles(const PcdHeader& header,
                                                   std::vector<std::string>& warnings) {
  std::vector<FieldRole> roles;
  for (const PcdField& field : header.fields) {
    std::optional<FieldRole> role = NamedRole(field.name);
    if (role && std::find(roles.begin(), roles.end(), *role) != roles.end()) {
      return Malformed("field " + field.name + " appears twice in FIELDS");
    }
    const std::optional<std::string> reason = role ? UnreadableReason(field, *role) : std::nullopt;
    if (reason && IsCoordinate(*role)) {
      return Malformed("field " + field.name + " has " + *reason + "; x y z need COUNT 1");
    }
    if (reason) warnings.push_back("field " + field.name + " skipped: " + *reason);
    roles.push_back(role && !reason ? *role : FieldRole::kSkipped);
  }
  if (CountRole(roles, IsCoordinate) != 3) {
    return Malformed("no x y z fields (FIELDS " + FieldNames(header) + ")");
  }
  DropIncompleteRoles(roles, warnings);
  return roles;
}

}  // namespace affmap::cloud_io_internal
