/* SPDX-License-Identifier: MIT */
#include "demo_zone.h"

static const sams_vec2 kShape[DEMO_SHAPE_POINTS] = {
    {0.45f, 0.3f}, {-0.25f, 0.3f}, {-0.25f, -0.3f}, {0.45f, -0.3f}};
static const sams_braking_measurement kBraking[] = {{1.25f, 0.30f}, {2.5f, 1.05f}};
/* The demo AGV's physics (scenes/demo.json): step 1 is BM*. */
static const sams_brake kBrakes[] = {{{0.0f, 0.25f}, SAMS_BRAKE_COULOMB, 120.0f},
                                     {{0.0f, -0.25f}, SAMS_BRAKE_COULOMB, 120.0f}};

/* The core's memory, sized for this vehicle: K points, K scratch, 2 K hull, K sampling. */
static sams_vehicle vehicle;
static sams_vec2 scratch[DEMO_ZONE_POINTS];
static sams_vec2 hull[SAMS_HULL_CAPACITY(DEMO_ZONE_POINTS)];
static sams_sampling_vertex work[DEMO_ZONE_POINTS];

sams_status demo_zone_compute(demo_zone_result* result) {
  sams_vehicle_config config;
  sams_velocity_box box = {1.96f, 2.04f, 0.34f, 0.66f};
  sams_zone_buffers buffers;
  sams_status status;

  config.shape = kShape;
  config.shape_count = DEMO_SHAPE_POINTS;
  config.braking = kBraking;
  config.braking_count = (int32_t)(sizeof kBraking / sizeof kBraking[0]);
  config.latency = 0.1f;
  config.arc_segments = DEMO_ARC_SEGMENTS;
  config.has_scanner = 1;
  config.scanner.x = 0.4f;
  config.scanner.y = 0.0f;
  config.scanner.theta = 0.0f;
  config.scanner.fov_min = -2.35619449f;
  config.scanner.fov_max = 2.35619449f;
  config.scanner.sectors = DEMO_SECTORS;
  config.scanner.unit = 0.001f;
  config.has_physics = 1;
  config.mass = 80.0f;
  config.brakes = kBrakes;
  config.brake_count = (int32_t)(sizeof kBrakes / sizeof kBrakes[0]);
  config.inertia = 6.4666667f;
  config.centroid.x = 0.1f;
  config.centroid.y = 0.0f;
  status = sams_prepare_vehicle(&config, &vehicle, &result->why);
  if (status != SAMS_SAFE) {
    return status;
  }

  buffers.points = result->points;
  buffers.points_capacity = DEMO_ZONE_POINTS;
  buffers.scratch = scratch;
  buffers.scratch_capacity = DEMO_ZONE_POINTS;
  buffers.hull = hull;
  buffers.hull_capacity = SAMS_HULL_CAPACITY(DEMO_ZONE_POINTS);
  buffers.sampling = work;
  buffers.sampling_capacity = DEMO_ZONE_POINTS;
  buffers.scan = result->scan;
  buffers.scan_capacity = DEMO_SECTORS;
  return sams_compute_zone(&vehicle, &box, &buffers, &result->zone, &result->why);
}
