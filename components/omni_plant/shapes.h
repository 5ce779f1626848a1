// The plant's shapes are components/geometry/shapes.h; this forward stays only for
// tests/omni_plant/shapes_test.cpp until that test moves to tests/geometry/.
#pragma once

#include "components/geometry/shapes.h"
