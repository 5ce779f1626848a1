#include "tests/dds/dds_peer.h"

#include "components/msgs/scalar.h"
#include "framework/core/serialize.h"
#include "tests/dds/child_process.h"

namespace cohort::testing {

dds::DdsOptions test_options() {
  dds::DdsOptions o;
  o.domain = test_domain();
  return o;
}

std::vector<std::uint8_t> scalar_cdr(double v) {
  std::vector<std::uint8_t> bytes;
  encode_cdr(msgs::Scalar{v}, bytes);
  return bytes;
}

}  // namespace cohort::testing
