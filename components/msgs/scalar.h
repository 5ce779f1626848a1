// A single number: the message of the basic components (signals, tests, examples).
#pragma once

#include "framework/core/msg.h"

namespace cohort::msgs {

struct Scalar {
  double value = 0;
  COHORT_MESSAGE("cohort::msgs::Scalar", value)
};

}  // namespace cohort::msgs
