#include "schema/schema_refs.h"

#include <cstdlib>

namespace affmap::schema_internal {
namespace {

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// Decodes one pointer token: URI percent-escapes first, then "~1" -> '/' and "~0" -> '~'.
std::string DecodeToken(std::string_view token) {
  std::string percent_decoded;
  for (size_t i = 0; i < token.size(); ++i) {
    if (token[i] == '%' && i + 2 < token.size()) {
      int high = HexDigit(token[i + 1]);
      int low = HexDigit(token[i + 2]);
      if (high >= 0 && low >= 0) {
        percent_decoded += static_cast<char>(high * 16 + low);
        i += 2;
        continue;
      }
    }
    percent_decoded += token[i];
  }
  std::string out;
  for (size_t i = 0; i < percent_decoded.size(); ++i) {
    if (percent_decoded[i] == '~' && i + 1 < percent_decoded.size()) {
      if (percent_decoded[i + 1] == '1') {
        out += '/';
        ++i;
        continue;
      }
      if (percent_decoded[i + 1] == '0') {
        out += '~';
        ++i;
        continue;
      }
    }
    out += percent_decoded[i];
  }
  return out;
}

/// The array index a token names, or -1 when it is not a canonical non-negative integer.
long ArrayIndex(const std::string& token) {
  if (token.empty() || token.size() > 9) return -1;
  if (token.size() > 1 && token[0] == '0') return -1;
  for (char c : token) {
    if (c < '0' || c > '9') return -1;
  }
  return std::strtol(token.c_str(), nullptr, 10);
}

}  // namespace

RefParts SplitRef(std::string_view ref) {
  size_t hash = ref.find('#');
  if (hash == std::string_view::npos) return {std::string(ref), ""};
  return {std::string(ref.substr(0, hash)), std::string(ref.substr(hash + 1))};
}

int FindDocument(const SchemaDocs& docs, std::string_view name) {
  for (size_t i = 0; i < docs.size(); ++i) {
    if (docs[i].first == name) return static_cast<int>(i);
  }
  for (size_t i = 0; i < docs.size(); ++i) {
    const nlohmann::json& doc = docs[i].second;
    if (!doc.is_object()) continue;
    auto id = doc.find("$id");
    if (id != doc.end() && id->is_string() && id->get_ref<const std::string&>() == name) {
      return static_cast<int>(i);
    }
  }
  size_t slash = name.rfind('/');
  if (slash == std::string_view::npos) return -1;
  return FindDocument(docs, name.substr(slash + 1));
}

const nlohmann::json* ResolvePointer(const nlohmann::json& root, std::string_view pointer) {
  const nlohmann::json* node = &root;
  if (pointer.empty()) return node;
  if (pointer[0] != '/') return nullptr;
  size_t start = 1;
  while (true) {
    size_t end = pointer.find('/', start);
    std::string token = DecodeToken(pointer.substr(
        start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (node->is_object()) {
      auto it = node->find(token);
      if (it == node->end()) return nullptr;
      node = &*it;
    } else if (node->is_array()) {
      long index = ArrayIndex(token);
      if (index < 0 || static_cast<size_t>(index) >= node->size()) return nullptr;
      node = &(*node)[static_cast<size_t>(index)];
    } else {
      return nullptr;
    }
    if (end == std::string_view::npos) return node;
    start = end + 1;
  }
}

RefTarget ResolveRef(const SchemaDocs& docs, int current, std::string_view ref) {
  RefParts parts = SplitRef(ref);
  int document = parts.document.empty() ? current : FindDocument(docs, parts.document);
  if (document < 0 || static_cast<size_t>(document) >= docs.size()) return {};
  const nlohmann::json* schema = ResolvePointer(docs[document].second, parts.fragment);
  if (schema == nullptr) return {};
  return {document, schema};
}

}  // namespace affmap::schema_internal
