// Errors found while loading a graph: each names file:line:column and says what was expected.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "framework/core/graph_spec.h"

namespace cohort {

struct Diagnostic {
  SourceLoc loc;
  std::string message;
  /// "file:line:column: error: message"
  std::string str() const;
};

class Diagnostics {
 public:
  void error(const SourceLoc& loc, std::string message) { items_.push_back({loc, std::move(message)}); }
  bool ok() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  /// One line per error, in the order found.
  void print(std::ostream& os) const;

 private:
  std::vector<Diagnostic> items_;
};

/// The candidate closest to `word` by edit distance, or "" when none is close.
std::string closest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace cohort
