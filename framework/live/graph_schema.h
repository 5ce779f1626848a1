// The JSON Schema (draft 2020-12) of the live graph channel's messages (topic /cohort/graph,
// schemaName cohort.Graph, schemaEncoding jsonschema), advertised with the channel.
#pragma once

namespace cohort::live {

inline constexpr const char* kGraphTopic = "/cohort/graph";
inline constexpr const char* kGraphSchemaName = "cohort.Graph";

/// The schema's text.
const char* graph_json_schema();

}  // namespace cohort::live
