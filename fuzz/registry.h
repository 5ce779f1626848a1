// The registry every fuzz entry builds graphs and decodes messages with: every built-in component.
#pragma once

#include "framework/core/registry.h"

namespace cohort::fuzz {

/// Every built-in component family, registered once.
const Registry& registry();

}  // namespace cohort::fuzz
