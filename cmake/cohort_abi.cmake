# COHORT_ABI_STAMP: the version, the compiler and a hash of the headers a component library is
# compiled against (COHORT_PUBLIC_HEADERS). The binary carries it (framework/cli/version.h) and
# cohort_add_component_library compiles it into each library; `cohort` loads a library only when
# the two are equal. Changing an installed header re-runs CMake, so the stamp follows it.
file(GLOB COHORT_PUBLIC_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}
     ${PROJECT_SOURCE_DIR}/framework/core/*.h ${PROJECT_SOURCE_DIR}/components/msgs/*.h)
list(SORT COHORT_PUBLIC_HEADERS)
set(abi_text "")
foreach(h ${COHORT_PUBLIC_HEADERS})
  file(READ ${PROJECT_SOURCE_DIR}/${h} content)
  string(APPEND abi_text "${h}\n${content}\n")
  set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${h})
endforeach()
string(SHA256 abi_hash "${abi_text}")
string(SUBSTRING ${abi_hash} 0 16 abi_hash)
set(abi_flavour "")
if(COHORT_SANITIZE)
  set(abi_flavour " sanitize")
endif()
set(COHORT_ABI_STAMP
    "cohort ${PROJECT_VERSION} abi ${abi_hash} ${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}${abi_flavour}")
