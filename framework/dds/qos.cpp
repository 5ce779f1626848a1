#include "framework/dds/qos.h"

namespace cohort::dds {

DdsQos dds_qos(Delivery d) {
  switch (d) {
    case Delivery::State: break;
    case Delivery::ReliableState: return DdsQos{true, false, 1};
    case Delivery::Latched: return DdsQos{true, true, 1};
    case Delivery::Event: return DdsQos{true, true, 16};
  }
  return DdsQos{false, false, 1};
}

}  // namespace cohort::dds
