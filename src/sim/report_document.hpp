#pragma once
// The report as a JSON document, for the layer's own writers (report_json() dumps it; the replay embeds it).

#include <nlohmann/json.hpp>

#include "veer/sim/report.hpp"

namespace veer::sim::detail {

/// The document report_json() writes (docs/replay-format.md, the report's fields).
[[nodiscard]] nlohmann::json report_document(const Report& r, const ReportJsonOptions& options);

}  // namespace veer::sim::detail
