#include "framework/live/graph_schema.h"

namespace cohort::live {

const char* graph_json_schema() {
  return R"json({
  "$schema": "https://json-schema.org/draft/2020-12/schema",
  "$id": "https://cohort.invalid/schemas/cohort.Graph.json",
  "title": "cohort.Graph",
  "description": "The running graph as cohort's live server sees it: topology, counts per topic, run control state.",
  "type": "object",
  "required": ["time_ns", "paused", "rate", "graph_file", "components", "connections", "topics", "replay"],
  "additionalProperties": false,
  "properties": {
    "time_ns": {"type": "integer", "description": "simulated time of the latest tick [ns]"},
    "paused": {"type": "boolean"},
    "rate": {"type": "number", "minimum": 0, "description": "simulated seconds per wall second; 0: as fast as possible"},
    "graph_file": {"type": "string"},
    "components": {
      "type": "array",
      "items": {
        "type": "object",
        "required": ["name", "type", "process", "rate_hz", "feedthrough", "params", "inputs", "outputs", "steps", "warnings"],
        "additionalProperties": false,
        "properties": {
          "name": {"type": "string"},
          "type": {"type": "string"},
          "process": {"type": "string", "description": "process tag; empty when untagged"},
          "rate_hz": {"type": "number", "exclusiveMinimum": 0},
          "feedthrough": {"type": "boolean"},
          "params": {"type": "object", "description": "every parameter, defaults filled in"},
          "inputs": {"type": "array", "items": {"$ref": "#/$defs/input"}},
          "outputs": {"type": "array", "items": {"$ref": "#/$defs/output"}},
          "steps": {"type": "integer", "minimum": 0, "description": "steps so far"},
          "warnings": {
            "type": "array",
            "items": {
              "type": "object",
              "required": ["text", "count"],
              "additionalProperties": false,
              "properties": {"text": {"type": "string"}, "count": {"type": "integer", "minimum": 1}}
            }
          }
        }
      }
    },
    "connections": {
      "type": "array",
      "items": {
        "type": "object",
        "required": ["from", "to"],
        "additionalProperties": false,
        "properties": {
          "from": {"type": "string", "description": "component.port, or an external channel's topic"},
          "to": {"type": "string", "description": "component.port"}
        }
      }
    },
    "topics": {
      "type": "array",
      "items": {
        "type": "object",
        "required": ["topic", "type", "count", "rate_hz", "last_ns", "stale", "dropped"],
        "additionalProperties": false,
        "properties": {
          "topic": {"type": "string"},
          "type": {"type": "string"},
          "count": {"type": "integer", "minimum": 0, "description": "samples published so far"},
          "rate_hz": {"type": "number", "minimum": 0, "description": "publishes per simulated second over the last second of simulated time"},
          "last_ns": {"type": "integer", "minimum": -1, "description": "stamp of the latest sample [ns]; -1: none yet"},
          "stale": {"type": "boolean", "description": "nothing published for 3 of its intervals (its producer's period, or its own mean interval when longer)"},
          "dropped": {"type": "integer", "minimum": 0, "description": "samples dropped downstream of the loop: slow live clients, the recorder's queue, DDS"}
        }
      }
    },
    "replay": {
      "oneOf": [
        {"type": "null"},
        {
          "type": "object",
          "required": ["start_ns", "end_ns"],
          "additionalProperties": false,
          "properties": {"start_ns": {"type": "integer"}, "end_ns": {"type": "integer"}}
        }
      ]
    }
  },
  "$defs": {
    "input": {
      "type": "object",
      "required": ["name", "type"],
      "additionalProperties": false,
      "properties": {"name": {"type": "string"}, "type": {"type": "string"}}
    },
    "output": {
      "type": "object",
      "required": ["name", "type", "topic"],
      "additionalProperties": false,
      "properties": {"name": {"type": "string"}, "type": {"type": "string"}, "topic": {"type": "string"}}
    }
  }
})json";
}

}  // namespace cohort::live
