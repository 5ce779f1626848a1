// Numbers as text for CSV, JSON and plot data: the shortest form that reads back to the same
// double (1.2, not 1.2000000000000002), so exported values compare equal to the recorded ones.
#pragma once

#include <string>

namespace cohort::report {

/// Shortest round-trip text of v; "nan", "inf" and "-inf" for the non-finite.
std::string number_text(double v);
/// As number_text, but non-finite values become `null` (JSON has no NaN).
std::string json_number(double v);

}  // namespace cohort::report
