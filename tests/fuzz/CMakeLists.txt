# The fuzz entries (fuzz/entries.h) on every input kept under fuzz/regressions/<entry>/ (inputs
# that once broke a reader) and on their seed corpora, in the normal suites: no clang needed.
cohort_test(fuzz_regressions_test SOURCES regressions_test.cpp DEPS cohort_fuzz_entries)
