#include "framework/dds/fragchain.h"

#include <dds/ddsi/q_radmin.h>
#include <string.h>

size_t cohort_dds_copy_fragchain(const struct nn_rdata* chain, size_t size, unsigned char* out) {
  size_t have = 0; /* bytes [0, have) are copied */
  for (const struct nn_rdata* f = chain; f != NULL && have < size; f = f->nextfrag) {
    if (f->min > have) break; /* a gap: defragmentation should have left none */
    if (f->maxp1 <= have) continue;
    const size_t end = f->maxp1 < size ? f->maxp1 : size;
    const unsigned char* payload = NN_RMSG_PAYLOADOFF(f->rmsg, NN_RDATA_PAYLOAD_OFF(f));
    memcpy(out + have, payload + (have - f->min), end - have);
    have = end;
  }
  return have;
}
