// What a test that takes part in DDS itself (a foreign writer, a late reader) needs beside the
// cohort processes it starts: a participant's options on the test's domain, and a sample's bytes.
#pragma once

#include <cstdint>
#include <vector>

#include "framework/dds/participant.h"

namespace cohort::testing {

/// Participant options on this test's DDS domain (test_domain(), child_process.h).
dds::DdsOptions test_options();

/// The CDR bytes of a msgs::Scalar holding v, as a cohort writer sends them.
std::vector<std::uint8_t> scalar_cdr(double v);

}  // namespace cohort::testing
