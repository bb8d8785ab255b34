/* SPDX-License-Identifier: MIT */
/* Host build of the C firmware example: computes the demo zone and prints the fields of
   `sams zone` that describe it (status, s, alpha, points, buffer_radius, scan) in its format;
   %.9g gives each float32 its own text, so equal text is equal bits. Exit 1 on a refusal. */
#include <stdio.h>
#include <string.h>

#include "demo_zone.h"

static demo_zone_result result;

static void print_pair(float a, float b) { printf("[%.9g, %.9g]", (double)a, (double)b); }

int main(void) {
  const sams_zone* z = &result.zone;
  sams_status status;
  char sentence[256];
  int32_t i;

  if (strcmp(sams_version(), SAMS_VERSION_STRING) != 0) {
    fprintf(stderr, "library %s, header %s\n", sams_version(), SAMS_VERSION_STRING);
    return 1;
  }
  status = demo_zone_compute(&result);
  if (status != SAMS_SAFE) {
    sams_describe(&result.why, sentence, sizeof sentence);
    fprintf(stderr, "%s\n", sentence);
    return 1;
  }
  printf("{\"status\": \"%s\", \"s\": ", sams_status_name(status));
  print_pair(z->box.s_min, z->box.s_max);
  printf(", \"alpha\": ");
  print_pair(z->box.alpha_min, z->box.alpha_max);
  printf(", \"points\": [");
  for (i = 0; i < z->point_count; ++i) {
    printf(i == 0 ? "" : ", ");
    print_pair(result.points[i].x, result.points[i].y);
  }
  printf("], \"buffer_radius\": %.9g, \"scan\": [", (double)z->radius.q);
  for (i = 0; i < z->scan_count; ++i) {
    printf(i == 0 ? "%d" : ", %d", (int)result.scan[i]);
  }
  printf("]}\n");
  return 0;
}
