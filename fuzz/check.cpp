#include <cstdio>
#include <cstdlib>

#include "fuzz/entries.h"

namespace cohort::fuzz {

void check(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "cohort fuzz: property broken: %s\n", what);
  std::abort();
}

}  // namespace cohort::fuzz
