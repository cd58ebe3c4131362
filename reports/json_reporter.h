// JsonReporter: the complete machine-readable report, one JSON document written at End():
//
//   { "schema_version", "provenance": {...},
//     "tables": [ { "title", "group_by", "bootstrap", "groups": [ {keys, counts, survival,
//                   metrics: {name: {unit, direction, every statistic}}} ] } ],
//     "episodes": [ every record given to AddRecords ] }
//
// Keys keep the order written here (nlohmann::ordered_json), so two reports diff line by line.
// NaN becomes null: JSON has no NaN, and null says "no value" without a magic number.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "reports/reporter.h"

namespace solobench::reports {

class JsonReporter : public Reporter {
 public:
  explicit JsonReporter(std::ostream& out, int indent = 2) : out_(out), indent_(indent) {}

 protected:
  void OnBegin(const RunContext& context) override;
  void OnAdd(const std::vector<AggregateRow>& rows, const std::string& title) override;
  void OnRecords(const std::vector<metrics::EpisodeRecord>& records) override;
  void OnEnd() override;

 private:
  std::ostream& out_;
  int indent_;
  nlohmann::ordered_json document_;
};

nlohmann::ordered_json ToJson(const RunContext& context);
// The context ToJson wrote (a store's run provenance); missing fields keep their defaults.
RunContext ContextFromJson(const nlohmann::json& provenance);
nlohmann::ordered_json ToJson(const AggregateRow& row);
nlohmann::ordered_json ToJson(const metrics::EpisodeRecord& record);

}  // namespace solobench::reports
