// The plant's shapes are components/geometry/shapes.h; this forward exists only because
// tests/omni_plant/shapes_test.cpp includes it.
#pragma once

#include "components/geometry/shapes.h"
