# framework/: knows nothing of robots. core depends on the standard library only; every other
# folder depends on core plus its one outside library.
cohort_library(cohort_core SOURCES core/params.cpp core/param_decl.cpp core/component.cpp core/context.cpp
               core/registry.cpp core/testing.cpp core/graph_spec.cpp core/schedule.cpp core/delivery.cpp)
add_subdirectory(graph)
add_subdirectory(record)
add_subdirectory(exec)
add_subdirectory(live)
add_subdirectory(dds)
add_subdirectory(cli)
