// Copying a received sample out of Cyclone's fragment chain (internal to framework/dds). The
// chain's layout is in Cyclone's internal q_radmin.h, included only by fragchain.c: it ties
// cohort to Cyclone 0.10.x.
#pragma once

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

struct nn_rdata;

/// Copies bytes [0, size) of the sample in `chain` to out; returns how many it found (less
/// than size if the chain has a gap).
size_t cohort_dds_copy_fragchain(const struct nn_rdata* chain, size_t size, unsigned char* out);

#ifdef __cplusplus
}
#endif
