#include "bench/support/paper_graphs.h"

#include <cstdlib>
#include <iostream>
#include <string>

#include "components/all_components.h"
#include "framework/graph/loader.h"

namespace cohort::bench {

const Registry& registry() {
  static const Registry reg = [] {
    Registry r;
    register_all_components(r);
    return r;
  }();
  return reg;
}

const GraphSpec& sim1() {
  static const GraphSpec g = [] {
    Diagnostics diag;
    auto s = load_graph(std::string(COHORT_SOURCE_DIR) + "/graphs/paper/sim1_convergence.yaml", registry(),
                        {}, diag);
    if (!s) {
      diag.print(std::cerr);
      std::exit(2);
    }
    return *s;
  }();
  return g;
}

}  // namespace cohort::bench
