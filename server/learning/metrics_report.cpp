// Table II as text and as JSON.
#include <cctype>
#include <cstdio>

#include "learning/metrics.h"

namespace affmap {
namespace {

using nlohmann::json;

constexpr const char* kHeaderFormat = "%-18s %9s %7s %12s %9s\n";
constexpr const char* kRowFormat = "%-18s %9.1f %7.1f %12.1f %9.1f\n";

/// "pushable_forward" -> "Pushable Forward", as the paper prints labels.
std::string DisplayName(std::string_view snake_case) {
  std::string name(snake_case);
  bool word_start = true;
  for (char& c : name) {
    if (c == '_') c = ' ';
    if (word_start && c != ' ') c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    word_start = c == ' ';
  }
  return name;
}

std::string FormatRow(const std::string& label, const PrecisionRecall& positive,
                      const PrecisionRecall& weighted) {
  char line[128];
  std::snprintf(line, sizeof(line), kRowFormat, label.c_str(), 100.0 * positive.precision,
                100.0 * positive.recall, 100.0 * weighted.precision, 100.0 * weighted.recall);
  return line;
}

json ScoresToJson(const PrecisionRecall& positive, const PrecisionRecall& weighted) {
  return {{"precision", positive.precision},
          {"recall", positive.recall},
          {"weighted_precision", weighted.precision},
          {"weighted_recall", weighted.recall}};
}

}  // namespace

std::string FormatTable2(const Table2& table) {
  char header[128];
  std::snprintf(header, sizeof(header), kHeaderFormat, "Label", "Precision", "Recall",
                "W.Precision", "W.Recall");
  std::string text = header;
  for (int label = 0; label < kNumLabels; ++label) {
    const LabelScores& row = table.labels[label];
    text += FormatRow(DisplayName(kLabelNames[label]), row.positive, row.weighted);
  }
  return text + FormatRow("Average", table.average_positive, table.average_weighted);
}

nlohmann::json Table2ToJson(const Table2& table) {
  json labels = json::array();
  for (int label = 0; label < kNumLabels; ++label) {
    const LabelScores& row = table.labels[label];
    json entry = {{"label", std::string(kLabelNames[label])},
                  {"tp", row.counts.true_positives},
                  {"fp", row.counts.false_positives},
                  {"fn", row.counts.false_negatives},
                  {"tn", row.counts.true_negatives}};
    entry.update(ScoresToJson(row.positive, row.weighted));
    labels.push_back(entry);
  }
  return {{"threshold", kDecisionThreshold},
          {"segments", table.segments},
          {"labels", labels},
          {"average", ScoresToJson(table.average_positive, table.average_weighted)}};
}

}  // namespace affmap
