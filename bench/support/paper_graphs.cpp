#include "bench/support/paper_graphs.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "components/all_components.h"
#include "framework/graph/loader.h"

namespace cohort::bench {

const Registry& registry() {
  return built_in_components();
}

GraphSpec shipped_graph(const std::string& path) {
  Diagnostics diag;
  auto s = load_graph(std::string(COHORT_SOURCE_DIR) + "/" + path, registry(), {}, diag);
  if (!s) {
    diag.print(std::cerr);
    std::exit(2);
  }
  return *s;
}

const GraphSpec& sim1() {
  static const GraphSpec g = shipped_graph("graphs/paper/sim1_convergence.yaml");
  return g;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

bool take_flag(int& argc, char** argv, const char* flag) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], flag) == 0) {
      for (int j = i; j + 1 < argc; ++j) argv[j] = argv[j + 1];
      --argc;
      return true;
    }
  return false;
}

}  // namespace cohort::bench
