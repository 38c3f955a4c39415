#pragma once
// The JSON form of the analysis results (summary.json of `greenpack run`, the output of
// `greenpack respond --json`): one writer per struct, so both commands spell every field alike.
// Non-finite numbers become null. Field meanings: docs/analysis.md, "Outputs".
#include <nlohmann/json.hpp>
#include <optional>

#include "results/ensemble_results.hpp"

namespace gp {

nlohmann::json json_number(double v);
nlohmann::json estimate_json(const analysis::Estimate& e);
// {"delta_T": [x, y, z], "delta_W_over_L": [x, y, z], "max_relative_residual": r}, in k d.
nlohmann::json sum_rule_json(const PlaneSumRule& s);
nlohmann::json features_json(const CutFeatures& f);
// The thresholds and choices behind every verdict.
nlohmann::json analysis_record_json(const AnalysisRecord& a);
nlohmann::json response_summary_json(const ResponseSummary& s);

}  // namespace gp
