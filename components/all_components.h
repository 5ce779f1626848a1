// Registers every component family built into this binary.
#pragma once

#include "framework/core/registry.h"

namespace cohort {
void register_all_components(Registry& r);
}  // namespace cohort
