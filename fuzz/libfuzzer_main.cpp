// One libFuzzer target: COHORT_FUZZ_ENTRY names the entry of fuzz/entries.h it runs.
#include "fuzz/entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cohort::fuzz::COHORT_FUZZ_ENTRY(data, size);
  return 0;
}
