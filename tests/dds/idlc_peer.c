/* A stock Cyclone DDS program built by idlc from `cohort idl` (every message type), as a user
 * would write one: it writes `feed` on cohort/feed/out and waits until cohort/doubled/out
 * carries 2 * feed. Exit status 0 when it did, 1 when it timed out, 2 on a DDS error.
 * Usage: idlc_peer DOMAIN FEED SECONDS (the domain is configured by CYCLONEDDS_URI). */
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>

#include "cohort.h"

int main(int argc, char** argv) {
  if (argc != 4) return 2;
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const double feed = atof(argv[2]);
  const double seconds = atof(argv[3]);
  const dds_entity_t p = dds_create_participant(domain, NULL, NULL);
  if (p < 0) return 2;
  const dds_entity_t feed_topic =
      dds_create_topic(p, &cohort_msgs_Scalar_desc, "cohort/feed/out", NULL, NULL);
  const dds_entity_t doubled_topic =
      dds_create_topic(p, &cohort_msgs_Scalar_desc, "cohort/doubled/out", NULL, NULL);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0); /* cohort's latest-value state */
  const dds_entity_t writer = dds_create_writer(p, feed_topic, qos, NULL);
  const dds_entity_t reader = dds_create_reader(p, doubled_topic, qos, NULL);
  dds_delete_qos(qos);
  if (feed_topic < 0 || doubled_topic < 0 || writer < 0 || reader < 0) return 2;
  const dds_time_t until = dds_time() + (dds_time_t)(seconds * 1e9);
  int status = 1;
  while (status == 1 && dds_time() < until) {
    cohort_msgs_Scalar out = {feed};
    dds_write(writer, &out);
    void* samples[1] = {NULL};
    cohort_msgs_Scalar in;
    samples[0] = &in;
    dds_sample_info_t info;
    while (dds_take(reader, samples, &info, 1, 1) > 0)
      if (info.valid_data && in.value == 2 * feed) {
        printf("received %g\n", in.value);
        status = 0;
      }
    dds_sleepfor(DDS_MSECS(20));
  }
  dds_delete(p);
  return status;
}
