# Graph files: core + yaml-cpp.
cohort_library(cohort_graph SOURCES diagnostics.cpp yaml_tree.cpp substitute.cpp include_resolver.cpp connection_patterns.cpp validate.cpp loader.cpp
               DEPS cohort_core PRIVATE_DEPS yaml-cpp)
