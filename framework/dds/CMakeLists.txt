# cohort_dds: the bridge between running graphs and Cyclone DDS (C API). The only folder that
# includes DDS headers. fragchain.c reads Cyclone's internal receive buffers (q_radmin.h), which
# ties it to Cyclone 0.10.x.
find_package(CycloneDDS REQUIRED)
if(CycloneDDS_VERSION VERSION_LESS 0.10 OR NOT CycloneDDS_VERSION VERSION_LESS 0.11)
  message(FATAL_ERROR "framework/dds needs Cyclone DDS 0.10.x (found ${CycloneDDS_VERSION})")
endif()
cohort_library(cohort_dds
               SOURCES topic_name.cpp idl.cpp qos.cpp participant.cpp sertype.cpp fragchain.c entities.cpp
                       dds_writer.cpp dds_reader.cpp writer_presence.cpp raw_writer.cpp matched.cpp
                       lockstep_link.cpp lockstep_peers.cpp lockstep_barrier.cpp dds_tap.cpp discovery.cpp
                       run_announcement.cpp
               DEPS cohort_core CycloneDDS::ddsc Threads::Threads)
