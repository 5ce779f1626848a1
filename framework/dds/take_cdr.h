// Taking what a reader's listener is told is waiting, as Cyclone's serialized samples: the loop
// shared by the bridge's readers (dds_reader.cpp) and the network recorder's taps (dds_tap.cpp),
// which differ only in what they do with a sample when their queue is full.
#pragma once

#include <mutex>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

namespace cohort::dds {

/// Takes every sample waiting in `reader`, 16 at a time, and calls keep(data, info) under `mutex`
/// for each one with valid data; keep owns the sample's reference (it queues the sample or
/// unreferences it) and returns whether it queued it. Samples without data (a dispose, a writer
/// gone) are unreferenced here. Returns whether keep queued any.
template <class Keep>
bool take_all_cdr(dds_entity_t reader, std::mutex& mutex, Keep&& keep) {
  constexpr int kBatch = 16;
  ddsi_serdata* data[kBatch];
  dds_sample_info_t info[kBatch];
  bool any = false;
  for (;;) {
    const dds_return_t n = dds_takecdr(reader, data, kBatch, info, DDS_ANY_STATE);
    if (n <= 0) break;
    std::lock_guard<std::mutex> lock(mutex);
    for (dds_return_t i = 0; i < n; ++i) {
      if (info[i].valid_data)
        any = keep(data[i], info[i]) || any;
      else
        ddsi_serdata_unref(data[i]);
    }
    if (n < kBatch) break;
  }
  return any;
}

}  // namespace cohort::dds
