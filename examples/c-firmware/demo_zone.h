/* SPDX-License-Identifier: MIT */
/* The firmware's safety function, independent of how its result is reported: the same source
   builds for the host (host_main.c) and, with a target's start-up code, for a microcontroller. */
#ifndef DEMO_ZONE_H
#define DEMO_ZONE_H

#include <sams/sams.h>

/* The demo vehicle (scenes/demo.json): 4 footprint points, L = 8, 540 scanner sectors. */
#define DEMO_SHAPE_POINTS 4
#define DEMO_ARC_SEGMENTS 8
#define DEMO_SECTORS 540
#define DEMO_ZONE_POINTS SAMS_ZONE_POINT_COUNT(DEMO_SHAPE_POINTS, DEMO_ARC_SEGMENTS)

/* Everything one cycle produces, in static memory (no heap, nothing large on the stack). */
typedef struct demo_zone_result {
  sams_zone zone;
  sams_diagnostic why;           /* why the cycle refused, when status is not SAMS_SAFE */
  sams_vec2 points[DEMO_ZONE_POINTS];
  int32_t scan[DEMO_SECTORS];
} demo_zone_result;

/* Prepares the demo vehicle once, then computes the zone of the velocity box
   {1.96, 2.04, 0.34, 0.66}. Returns SAMS_SAFE or the status that refused the input. */
sams_status demo_zone_compute(demo_zone_result* result);

#endif /* DEMO_ZONE_H */
