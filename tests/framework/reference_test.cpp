// Behaviour does not change by accident: two short graphs record the same bytes as the reference
// recordings committed in recordings/reference/. When a change of behaviour is intended,
// regenerate them with `make references` (the same commands as below) and commit them with it.
#include <gtest/gtest.h>

#include "tests/support/cli_run.h"

using namespace cohort::testing;

namespace {

struct Reference {
  const char* file;  ///< under recordings/reference/
  const char* run;   ///< `cohort run` arguments, from the repository top
};

// Keep in step with the Makefile's `references` target.
const Reference kReferences[] = {
    {"sim1_3s.mcap", "graphs/paper/sim1_convergence.yaml --duration 3"},
    {"integrator.mcap", "graphs/examples/integrator.yaml"},
};

}  // namespace

TEST(Reference, GraphsRecordTheCommittedBytes) {
  for (const Reference& r : kReferences) {
    const std::string out = scratch_path("reference", r.file);
    const CliResult res =
        run_cohort_in(COHORT_SOURCE_DIR, std::string("run ") + r.run + " -q --record " + out);
    ASSERT_EQ(res.code, 0) << res.err;
    const std::string want = read_file(std::string(COHORT_SOURCE_DIR) + "/recordings/reference/" + r.file);
    ASSERT_FALSE(want.empty()) << "recordings/reference/" << r.file << " is missing";
    EXPECT_TRUE(read_file(out) == want)
        << "cohort run " << r.run << " no longer records the bytes of recordings/reference/" << r.file
        << "; if the change of behaviour is intended, run `make references` and commit the result";
  }
}
