#include <iostream>
#include "framework/graph/loader.h"
#include "tests/framework/test_components.h"
int main(int argc, char** argv) {
  auto reg = cohort::testing_components::make_registry();
  for (int i = 1; i < argc; ++i) {
    cohort::Diagnostics d;
    auto s = cohort::load_graph(argv[i], reg, {}, d);
    std::cout << "== " << argv[i] << (s ? " OK" : "") << "\n";
    d.print(std::cout);
  }
}
