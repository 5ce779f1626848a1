#include "framework/dds/qos.h"

namespace cohort::dds {

DdsQos default_qos(DdsKind kind) {
  switch (kind) {
    case DdsKind::Event: return DdsQos{true, true, 16};
    case DdsKind::State: break;
  }
  return DdsQos{false, false, 1};
}

}  // namespace cohort::dds
