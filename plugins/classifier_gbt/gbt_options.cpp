#include "gbt_options.h"

#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "classifier_checks.h"

namespace affmap::gbt {
namespace {

using classifier::ReadBoundedInteger;
using classifier::ReadBoundedNumber;
using nlohmann::json;

constexpr double kUnbounded = std::numeric_limits<double>::infinity();
constexpr long long kLargestSeed = 1LL << 53;  // exact in a JSON number

/// Reads one key's value into the options; false with a message naming the key.
using OptionReader =
    std::function<bool(const json& value, const std::string& key, BoostOptions*, std::string*)>;

OptionReader Number(double BoostOptions::*member, double low, bool low_open, double high) {
  return [=](const json& value, const std::string& key, BoostOptions* options, std::string* error) {
    return ReadBoundedNumber(value, key, low, low_open, high, &(options->*member), error);
  };
}

OptionReader TreeNumber(double TreeOptions::*member, double low, bool low_open, double high) {
  return [=](const json& value, const std::string& key, BoostOptions* options, std::string* error) {
    return ReadBoundedNumber(value, key, low, low_open, high, &(options->tree.*member), error);
  };
}

template <typename Integer>
OptionReader Count(Integer* (*field)(BoostOptions*), long long low, long long high) {
  return [=](const json& value, const std::string& key, BoostOptions* options, std::string* error) {
    long long number = 0;
    if (!ReadBoundedInteger(value, key, low, high, &number, error)) return false;
    *field(options) = static_cast<Integer>(number);
    return true;
  };
}

/// "monotone": one array per label of one sign (-1, 0 or 1) per feature.
bool ReadMonotone(const json& value, const std::string& key, BoostOptions* options,
                  std::string* error) {
  const auto refuse = [&] {
    return classifier::Refuse(error, "option " + key +
                                         " must be an array of arrays of -1, 0 and 1 (one array "
                                         "per label, one sign per feature)");
  };
  if (!value.is_array()) return refuse();
  std::vector<std::vector<int8_t>> signs;
  for (const json& label : value) {
    if (!label.is_array()) return refuse();
    std::vector<int8_t>& row = signs.emplace_back();
    for (const json& sign : label) {
      // Compared as a double, so that a huge unsigned number cannot wrap round to -1.
      const double value = sign.is_number_integer() ? sign.get<double>() : 2.0;
      if (value != -1.0 && value != 0.0 && value != 1.0) return refuse();
      row.push_back(static_cast<int8_t>(value));
    }
  }
  options->monotone = std::move(signs);
  return true;
}

const std::map<std::string, OptionReader>& Readers() {
  static const std::map<std::string, OptionReader> readers = {
      {"num_trees", Count<int>([](BoostOptions* o) { return &o->num_trees; }, 1, 5000)},
      {"bags", Count<int>([](BoostOptions* o) { return &o->bags; }, 1, 20)},
      {"max_depth", Count<int>([](BoostOptions* o) { return &o->tree.max_depth; }, 1, 12)},
      {"max_bins", Count<int>([](BoostOptions* o) { return &o->max_bins; }, 2, 256)},
      {"seed", Count<uint64_t>([](BoostOptions* o) { return &o->seed; }, 0, kLargestSeed)},
      {"learning_rate", TreeNumber(&TreeOptions::learning_rate, 0, true, 1)},
      {"l2", TreeNumber(&TreeOptions::l2, 0, false, kUnbounded)},
      {"min_child_hessian", TreeNumber(&TreeOptions::min_child_hessian, 0, false, kUnbounded)},
      {"min_split_gain", TreeNumber(&TreeOptions::min_split_gain, 0, false, kUnbounded)},
      {"row_subsample", Number(&BoostOptions::row_subsample, 0, true, 1)},
      {"column_subsample", Number(&BoostOptions::column_subsample, 0, true, 1)},
      {"positive_weight",
       Number(&BoostOptions::positive_weight, 0, true, classifier::kMaxPositiveWeight)},
      {"monotone", ReadMonotone},
  };
  return readers;
}

}  // namespace

bool ParseBoostOptions(const json& object, const BoostOptions& base, BoostOptions* out,
                       std::string* error) {
  if (!object.is_object()) return classifier::Refuse(error, "options must be a JSON object");
  BoostOptions options = base;
  for (const auto& [key, value] : object.items()) {
    const auto reader = Readers().find(key);
    if (reader == Readers().end()) return classifier::Refuse(error, "unknown option '" + key + "'");
    if (!reader->second(value, key, &options, error)) return false;
  }
  *out = options;
  return true;
}

bool CheckMonotoneShape(const BoostOptions& options, size_t cols, size_t num_labels,
                        std::string* error) {
  if (options.monotone.empty()) return true;
  if (options.monotone.size() != num_labels) {
    return classifier::Refuse(error, "monotone lists " + std::to_string(options.monotone.size()) +
                                         " labels, the rows have " + std::to_string(num_labels));
  }
  for (size_t label = 0; label < num_labels; ++label) {
    if (options.monotone[label].size() != cols) {
      return classifier::Refuse(error, "monotone lists " +
                                           std::to_string(options.monotone[label].size()) +
                                           " features for label " + std::to_string(label) +
                                           ", the rows have " + std::to_string(cols));
    }
  }
  return true;
}

json BoostOptionsToJson(const BoostOptions& options) {
  json recorded = {{"num_trees", options.num_trees},
                   {"max_depth", options.tree.max_depth},
                   {"max_bins", options.max_bins},
                   {"seed", options.seed},
                   {"learning_rate", options.tree.learning_rate},
                   {"l2", options.tree.l2},
                   {"min_child_hessian", options.tree.min_child_hessian},
                   {"min_split_gain", options.tree.min_split_gain},
                   {"row_subsample", options.row_subsample},
                   {"column_subsample", options.column_subsample}};
  // Recorded only when not the default, so that builds without these options still read the
  // files that do not use them.
  if (options.positive_weight != 1.0) recorded["positive_weight"] = options.positive_weight;
  if (options.bags != 1) recorded["bags"] = options.bags;
  if (!options.monotone.empty()) recorded["monotone"] = options.monotone;
  return recorded;
}

}  // namespace affmap::gbt
