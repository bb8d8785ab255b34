/* SPDX-License-Identifier: MIT */
/* The C API of the SAMS core (C99; the same functions as the C++ API of sams/pipeline.hpp).

   Plain structs, caller-provided memory, no heap, no callbacks, no global state: every function
   is reentrant. A C program links it with the C driver and without libstdc++:
       cc -std=c99 app.c $(pkg-config --cflags --libs sams)      (or CMake target sams::core)

   One cycle:
       static sams_vehicle vehicle;                  (about 97 kB: keep it out of the stack)
       static sams_vec2 points[K], scratch[K], hull[2 * K];
       static sams_sampling_vertex work[K];
       static int32_t scan[N];                       (K = SAMS_ZONE_POINT_COUNT(n, L), N sectors)
       sams_diagnostic why;
       if (sams_prepare_vehicle(&config, &vehicle, &why) != SAMS_SAFE) { refuse to start }
       sams_zone_buffers buffers = {points, K, scratch, K, hull, 2 * K, work, K, scan, N};
       sams_zone zone;
       if (sams_compute_zone(&vehicle, &box, &buffers, &zone, &why) != SAMS_SAFE) { stop }

   Conventions of every function below:
   - The return value is SAMS_SAFE or the first rule of the input domain (SPEC §3) that the input
     breaks; on any other value the outputs hold nothing usable (counts are 0) and a vehicle in
     motion must be stopped.
   - `why` may be NULL; otherwise it receives the status, the field, index and value that broke the
     rule and the limit it was compared with (sams_describe makes a sentence of it).
   - Every other pointer must be valid. An array is given as a pointer and its capacity in
     elements; a negative capacity or count reads as 0. A capacity that is too small fails with
     SAMS_CAPACITY_EXCEEDED before anything is written.
   - Floats are IEEE-754 binary32; results are bit-identical to the C++ API's. */
#ifndef SAMS_SAMS_H
#define SAMS_SAMS_H

#include <stddef.h>
#include <stdint.h>

#include "sams/version.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Limits of the input domain (sams/limits.hpp; the C API checks that they agree) ---- */

#define SAMS_MAX_SHAPE_POINTS 64   /* footprint points n */
#define SAMS_MAX_MEASUREMENTS 16   /* braking table entries m */
#define SAMS_MIN_ARC_SEGMENTS 5    /* L, the paper's L > 4 */
#define SAMS_MAX_ARC_SEGMENTS 64
#define SAMS_DEFAULT_ARC_SEGMENTS 8
#define SAMS_MAX_SECTORS 4096      /* scanner sectors N */
#define SAMS_MAX_BRAKES 16         /* brakes of the physics */

/* Buffer sizes, in elements: K zone points of a vehicle with n footprint points and L arc
   segments, and the hull buffer for K points. Usable in array declarations. */
#define SAMS_ZONE_POINT_COUNT(n, arc_segments) ((n) + 4 * (n) * ((arc_segments) + 1))
#define SAMS_HULL_CAPACITY(point_count) (2 * (point_count))
#define SAMS_MAX_ZONE_POINTS SAMS_ZONE_POINT_COUNT(SAMS_MAX_SHAPE_POINTS, SAMS_MAX_ARC_SEGMENTS)

/* ---- Status ---- */

/* Result of every function. Values are those of sams::Status (stable: corpus files and reports
   store them); SAMS_SAFE is the only success. sams_status_name gives the canonical name. */
typedef enum sams_status {
  SAMS_SAFE = 0,                           /* computed; every output is valid */
  SAMS_VALUE_NOT_FINITE = 1,               /* a number is NaN or +-inf */
  SAMS_SHAPE_EMPTY = 2,                    /* the footprint (or a point set) has no points */
  SAMS_SHAPE_TOO_LARGE = 3,                /* more than SAMS_MAX_SHAPE_POINTS footprint points */
  SAMS_SHAPE_COORDINATE_OUT_OF_RANGE = 4,  /* |x| or |y| of a footprint point above 100 m */
  SAMS_BRAKING_TABLE_EMPTY = 5,            /* no braking measurement */
  SAMS_BRAKING_TABLE_TOO_LARGE = 6,        /* more than SAMS_MAX_MEASUREMENTS measurements */
  SAMS_BRAKING_SPEED_NOT_POSITIVE = 7,     /* v_1 <= 0 */
  SAMS_BRAKING_SPEEDS_NOT_INCREASING = 8,  /* v_j <= v_{j-1} */
  SAMS_BRAKING_SPEED_TOO_HIGH = 9,         /* v_m above 30 m/s */
  SAMS_BRAKING_DISTANCE_OUT_OF_RANGE = 10, /* s_j <= 0 or above 1000 m */
  SAMS_BRAKING_TIME_TOO_LONG = 11,         /* s_j / v_j above 1000 s */
  SAMS_BRAKING_TABLE_NOT_CONVEX = 12,      /* a slope of the table decreases (assumption A3b) */
  SAMS_LATENCY_OUT_OF_RANGE = 13,          /* latency outside [0, 10] s */
  SAMS_ARC_SEGMENTS_OUT_OF_RANGE = 14,     /* L outside [5, 64] */
  SAMS_VELOCITY_INTERVAL_REVERSED = 15,    /* v_min > v_max or w_min > w_max (also s, alpha) */
  SAMS_SPEED_OUT_OF_RANGE = 16,            /* |v| above 30 m/s */
  SAMS_TURN_RATE_OUT_OF_RANGE = 17,        /* |w| above 20 rad/s */
  SAMS_SPEED_BEYOND_BRAKING_TABLE = 18,    /* u = sqrt(v^2 + D^2 w^2) above 1.5 v_m */
  SAMS_ARC_SEGMENTS_TOO_FEW = 19,          /* |alpha| / L >= pi/2 */
  SAMS_SCANNER_UNIT_OUT_OF_RANGE = 20,     /* unit outside [1e-6, 1] m */
  SAMS_SCANNER_SECTORS_OUT_OF_RANGE = 21,  /* N outside [1, SAMS_MAX_SECTORS] */
  SAMS_SCANNER_FOV_OUT_OF_RANGE = 22,      /* fov_min or fov_max outside [-pi, pi] */
  SAMS_SCANNER_FOV_REVERSED = 23,          /* fov_min >= fov_max */
  SAMS_SCANNER_OUTSIDE_SHAPE = 24,         /* scanner position outside conv(shape) */
  SAMS_SCAN_OVERFLOW = 25,                 /* a sector distance beyond 2^20 units */
  SAMS_CAPACITY_EXCEEDED = 26,             /* a caller buffer is too small; nothing was written */
  SAMS_BRAKING_ANGLE_RANGE_TOO_WIDE = 27,  /* alpha_max - alpha_min above one turn */
  SAMS_BUFFER_RADIUS_NEGATIVE = 28,        /* q < 0 given to sams_sampling */
  /* Coming with the domain rules of 0.2 (sams::Status gains them in the same release): */
  SAMS_SHAPE_TOO_SMALL = 29,               /* D = max |R_i| below 1 mm */
  SAMS_BRAKING_SPEED_TOO_LOW = 30,         /* 0 < v_1 below 1 mm/s */
  SAMS_PHYSICS_MASS_OUT_OF_RANGE = 31,     /* mass <= 0 or above 1e6 kg */
  SAMS_PHYSICS_BRAKES_EMPTY = 32,          /* physics without a brake */
  SAMS_PHYSICS_BRAKES_TOO_MANY = 33,       /* more than 16 brakes */
  SAMS_PHYSICS_BRAKE_KIND_INVALID = 34,    /* not one of the four kinds */
  SAMS_PHYSICS_BRAKE_VISCOUS = 35,         /* viscous brakes are excluded (A3b) */
  SAMS_PHYSICS_BRAKE_COEFFICIENT_OUT_OF_RANGE = 36, /* c <= 0 or above 1e7 */
  SAMS_PHYSICS_COORDINATE_OUT_OF_RANGE = 37,/* a brake or the centroid beyond +/-100 m */
  SAMS_PHYSICS_INERTIA_OUT_OF_RANGE = 38,  /* J not above m |centroid|^2 */
  SAMS_PHYSICS_DISSIPATION_RATIO_TOO_LARGE = 39, /* rho above 1000 in some direction */
  SAMS_STATUS_COUNT = 40                   /* number of values, not a status */
} sams_status;

/* Canonical snake_case name of a status ("braking_table_not_convex", the JSON `status` field of
   the sams command); "unknown_status" for a value that is not a status. Never NULL. */
const char* sams_status_name(sams_status status);

/* Where and why an input was rejected: field path ("braking"), index within it (-1 when the field
   is not an array), member ("v", or NULL), the offending value and the limit it was compared with
   (0 for a rule without one). field and member point to static strings. */
typedef struct sams_diagnostic {
  sams_status status;
  const char* field;
  int32_t index;
  const char* member;
  double value;
  double limit;
} sams_diagnostic;

/* Writes the sentence of a diagnostic ("braking_table_not_convex: braking[2].s = ...") into
   buffer, NUL-terminated when capacity > 0 and truncated to fit; buffer may be NULL when capacity
   is 0. Returns the number of characters the whole sentence needs (without the NUL).
   In the library sams_text (pkg-config adds it; CMake: sams::text): it formats with snprintf. */
size_t sams_describe(const sams_diagnostic* diagnostic, char* buffer, size_t capacity);

/* Version of the linked library, "MAJOR.MINOR.PATCH" (compare with SAMS_VERSION_STRING of the
   header the program was compiled with). Never NULL. */
const char* sams_version(void);

/* ---- Values ---- */

typedef struct sams_vec2 {
  float x;
  float y;
} sams_vec2;

/* One straight braking measurement: braking from speed v (m/s) took distance s (m). */
typedef struct sams_braking_measurement {
  float v;
  float s;
} sams_braking_measurement;

/* The velocity box [v_min, v_max] x [w_min, w_max] (m/s, rad/s) that covers the true motion. */
typedef struct sams_velocity_box {
  float v_min;
  float v_max;
  float w_min;
  float w_max;
} sams_velocity_box;

/* Step 1* result: every braking configuration (s, alpha) of the velocity box lies inside. */
typedef struct sams_braking_box {
  float s_min;
  float s_max;
  float alpha_min;
  float alpha_max;
} sams_braking_box;

/* One braking configuration: arc length s (m) of the reference point, heading change alpha (rad). */
typedef struct sams_braking_config {
  float s;
  float alpha;
} sams_braking_config;

/* Buffer radius q = q_a + q_b + q_num of step 2* (m). */
typedef struct sams_buffer_radius {
  float q_a;   /* h^2 / 6 max(|s_min|, |s_max|): non-linearity of the translation */
  float q_b;   /* (1 - cos h) D: arc-to-chord distance of the rotation */
  float q_num; /* max(0.001 max |W_k|, 1e-30 m): the numerical margin */
  float q;
} sams_buffer_radius;

/* Laser scanner: pose (x, y, theta) in the vehicle frame C0, field of view [fov_min, fov_max]
   (rad, scanner frame) split into `sectors` equal sectors, distances in multiples of `unit` (m). */
typedef struct sams_scanner_config {
  float x;
  float y;
  float theta;
  float fov_min;
  float fov_max;
  int32_t sectors;
  float unit;
} sams_scanner_config;

/* Brake kinds (sams_brake.kind; the values of sams::BrakeKind): the force at the brake's point as a
   function of that point's speed w. */
#define SAMS_BRAKE_COULOMB 0      /* F = c (N) */
#define SAMS_BRAKE_PROPORTIONAL 1 /* F = c w (N s/m) */
#define SAMS_BRAKE_POWER 2        /* F = c / w (c is the power, W) */
#define SAMS_BRAKE_VISCOUS 3      /* F = c w^2: excluded by A3b, refused */

/* One brake of the physics (SPEC §5 `physics.brakes`). */
typedef struct sams_brake {
  sams_vec2 at;  /* its point in C0 (m) */
  uint8_t kind;  /* SAMS_BRAKE_* */
  float c;       /* N, N s/m or W by kind */
} sams_brake;

/* A vehicle configuration as the caller gives it (SPEC §3, §5). The arrays are read only by
   sams_prepare_vehicle / sams_validate_vehicle, which copy what they keep. */
typedef struct sams_vehicle_config {
  const sams_vec2* shape;                  /* footprint R_1..R_n in C0 (m) */
  int32_t shape_count;
  const sams_braking_measurement* braking; /* braking table, v increasing */
  int32_t braking_count;
  float latency;                           /* s */
  int32_t arc_segments;                    /* L; SAMS_DEFAULT_ARC_SEGMENTS is the usual choice */
  int32_t has_scanner;                     /* nonzero: `scanner` is used, and step 3* runs */
  sams_scanner_config scanner;
  /* The physics (SPEC §5 `physics`), used when has_physics is nonzero: step 1 is then BM*, unless
     paper_braking_model is nonzero (the paper's BM). No defaults here: inertia and centroid are
     explicit (a file reader fills in the uniform-density ones). Zero-initialised: no physics. */
  float mass;                              /* kg */
  const sams_brake* brakes;
  int32_t brake_count;                     /* 1 .. SAMS_MAX_BRAKES */
  float inertia;                           /* J about C0's origin (kg m^2) */
  sams_vec2 centroid;                      /* the mass centre in C0 (m) */
  int32_t has_physics;
  int32_t paper_braking_model;
} sams_vehicle_config;

/* A prepared vehicle: the validated configuration and its derived constants. Opaque: only
   sams_prepare_vehicle writes it. An object it has not accepted (e.g. zero-initialised) is
   treated as the empty configuration: every function taking it fails with SAMS_SHAPE_EMPTY. */
#if defined(__ARM_FP) && !(__ARM_FP & 8)
/* Double in software (Cortex-M4F): the prepared scanner also keeps its rays rounded to float. */
#define SAMS_VEHICLE_STORAGE_DOUBLES 18634
#else
#define SAMS_VEHICLE_STORAGE_DOUBLES 12488
#endif
typedef struct sams_vehicle {
  double storage[SAMS_VEHICLE_STORAGE_DOUBLES];
  uint32_t prepared;
} sams_vehicle;

/* Work space of step 3*, one element per hull vertex. Opaque. */
#define SAMS_SAMPLING_VERTEX_DOUBLES 8
typedef struct sams_sampling_vertex {
  double opaque[SAMS_SAMPLING_VERTEX_DOUBLES];
} sams_sampling_vertex;

/* Caller memory of one cycle, sizes in elements. For a vehicle with n points, L arc segments and
   N sectors (K = SAMS_ZONE_POINT_COUNT(n, L)): points K, scratch K, hull SAMS_HULL_CAPACITY(K),
   sampling K, scan N. Without a scanner, sampling and scan may be NULL with capacity 0; sampling
   always in a core built with SAMS_SCAN_STREAMED=1, whose step 3* derives its vertices where it
   reads them. */
typedef struct sams_zone_buffers {
  sams_vec2* points;
  int32_t points_capacity;
  sams_vec2* scratch;
  int32_t scratch_capacity;
  sams_vec2* hull;
  int32_t hull_capacity;
  sams_sampling_vertex* sampling;
  int32_t sampling_capacity;
  int32_t* scan;
  int32_t scan_capacity;
} sams_zone_buffers;

/* What one cycle computed. The arrays are in the sams_zone_buffers given to sams_compute_zone:
   W = points[0 .. point_count), conv(W) = hull[0 .. hull_count) counter-clockwise, and the scan
   d_j = scan[0 .. scan_count) in units (scan_count = N, or 0 without a scanner). */
typedef struct sams_zone {
  sams_braking_box box;
  sams_buffer_radius radius;
  int32_t point_count;
  int32_t hull_count;
  int32_t scan_count;
} sams_zone;

/* ---- The vehicle, once per configuration ---- */

/* Checks every configuration rule of SPEC §3 before any arithmetic on the values, in this order:
   shape (SAMS_SHAPE_EMPTY, SAMS_SHAPE_TOO_LARGE, SAMS_VALUE_NOT_FINITE,
   SAMS_SHAPE_COORDINATE_OUT_OF_RANGE), braking table (SAMS_BRAKING_TABLE_EMPTY,
   SAMS_BRAKING_TABLE_TOO_LARGE, SAMS_VALUE_NOT_FINITE, SAMS_BRAKING_SPEED_NOT_POSITIVE,
   SAMS_BRAKING_SPEEDS_NOT_INCREASING, SAMS_BRAKING_SPEED_TOO_HIGH,
   SAMS_BRAKING_DISTANCE_OUT_OF_RANGE, SAMS_BRAKING_TIME_TOO_LONG, SAMS_BRAKING_TABLE_NOT_CONVEX),
   latency (SAMS_VALUE_NOT_FINITE, SAMS_LATENCY_OUT_OF_RANGE), SAMS_ARC_SEGMENTS_OUT_OF_RANGE, and
   with has_scanner the scanner (SAMS_VALUE_NOT_FINITE, SAMS_SCANNER_UNIT_OUT_OF_RANGE,
   SAMS_SCANNER_SECTORS_OUT_OF_RANGE, SAMS_SCANNER_FOV_OUT_OF_RANGE, SAMS_SCANNER_FOV_REVERSED,
   SAMS_SCANNER_OUTSIDE_SHAPE), and with has_physics the physics (SAMS_PHYSICS_*, SAMS_VALUE_NOT_FINITE).
   Returns the first rule broken, or SAMS_SAFE. Writes only `why`. */
sams_status sams_validate_vehicle(const sams_vehicle_config* config, sams_diagnostic* why);

/* sams_validate_vehicle, then copies the configuration into `vehicle` with its derived constants
   (D = max |R_i|, the scanner's sector rays). Fails as sams_validate_vehicle; `vehicle` is written
   only on SAMS_SAFE, so a vehicle prepared before stays usable after a rejected configuration. */
sams_status sams_prepare_vehicle(const sams_vehicle_config* config, sams_vehicle* vehicle,
                                 sams_diagnostic* why);

/* ---- One cycle ---- */

/* Steps 1*, 2*, hull and 3* (with a scanner) for one velocity box. Checks the capacities of all
   buffers first (SAMS_CAPACITY_EXCEEDED, field "points", "scratch", "hull", "sampling" or "scan"),
   then the box, then computes. Fails as sams_braking_model_interval, sams_safety_zone_interval
   and sams_sampling (SAMS_SCAN_OVERFLOW); SAMS_SHAPE_EMPTY for an unprepared vehicle. On
   SAMS_SAFE `zone` and the buffers hold the braking box, W, q, conv(W) and the scan; otherwise
   `zone` is all zero and the vehicle must stop. */
sams_status sams_compute_zone(const sams_vehicle* vehicle, const sams_velocity_box* velocity,
                              const sams_zone_buffers* buffers, sams_zone* zone, sams_diagnostic* why);

/* ---- The steps one by one (tests, tools, a controller that splits the cycle) ---- */

/* Step 1: BM(v, w) = (tau(u) + latency) (v, w) with u = sqrt(v^2 + D^2 w^2). Fails with
   SAMS_VALUE_NOT_FINITE, SAMS_SPEED_OUT_OF_RANGE, SAMS_TURN_RATE_OUT_OF_RANGE or
   SAMS_SPEED_BEYOND_BRAKING_TABLE (u above 1.5 v_m); *out is zero on failure. */
sams_status sams_braking_model(const sams_vehicle* vehicle, float v, float w, sams_braking_config* out,
                               sams_diagnostic* why);

/* Step 1*: the box [s_min, s_max] x [alpha_min, alpha_max] that contains the exact BM(v, w) of every
   (v, w) of the velocity box (BM-2). Fails as sams_braking_model, or with
   SAMS_VELOCITY_INTERVAL_REVERSED. */
sams_status sams_braking_model_interval(const sams_vehicle* vehicle, const sams_velocity_box* velocity,
                                        sams_braking_box* out, sams_diagnostic* why);

/* Step 2: n (L + 1) points whose convex hull with the footprint contains every arc of the braking
   motion (SZ-1); *count = n (L + 1). Fails with SAMS_VALUE_NOT_FINITE, SAMS_ARC_SEGMENTS_TOO_FEW
   (|alpha| / L >= pi/2) or SAMS_CAPACITY_EXCEEDED (capacity below n (L + 1)); *count = 0 then. */
sams_status sams_safety_zone(const sams_vehicle* vehicle, const sams_braking_config* config,
                             sams_vec2* out, int32_t capacity, int32_t* count, sams_diagnostic* why);

/* Step 2*: W = the footprint, then the points of the four corner motions (K =
   SAMS_ZONE_POINT_COUNT(n, L) points), and the buffer radius q; A(W; q) contains every motion of
   the box (SZ-2). Fails with SAMS_VALUE_NOT_FINITE, SAMS_VELOCITY_INTERVAL_REVERSED (s_min > s_max
   or alpha_min > alpha_max), SAMS_ARC_SEGMENTS_TOO_FEW, SAMS_BRAKING_ANGLE_RANGE_TOO_WIDE or
   SAMS_CAPACITY_EXCEEDED (capacity below K); *count = 0 then. */
sams_status sams_safety_zone_interval(const sams_vehicle* vehicle, const sams_braking_box* box,
                                      sams_vec2* out, int32_t capacity, int32_t* count,
                                      sams_buffer_radius* radius, sams_diagnostic* why);

/* Convex hull of `count` finite points, counter-clockwise from the lexicographically smallest;
   duplicate and collinear points are dropped, so 1 or 2 vertices are valid results. The
   orientation predicate is exact, so this is the exact hull of the input. Needs scratch of
   `count` and hull of SAMS_HULL_CAPACITY(count) elements. Fails with SAMS_SHAPE_EMPTY (count 0)
   or SAMS_CAPACITY_EXCEEDED; *hull_count = 0 then. Writes `why` (field "hull") when not NULL. */
sams_status sams_convex_hull(const sams_vec2* points, int32_t count, sams_vec2* scratch,
                             int32_t scratch_capacity, sams_vec2* hull, int32_t hull_capacity,
                             int32_t* hull_count, sams_diagnostic* why);

/* Step 3*: for each sector j of the vehicle's scanner the smallest d_j with d_j unit >= the largest
   distance from the scanner of A(hull; q) inside the sector (SC-1). `hull` is conv(W) in C0,
   counter-clockwise, with the scanner inside; `work` needs hull_count elements, `scan` N. Fails
   with SAMS_SCANNER_SECTORS_OUT_OF_RANGE (the vehicle has no scanner: N = 0),
   SAMS_CAPACITY_EXCEEDED, SAMS_SHAPE_EMPTY (hull_count 0), SAMS_VALUE_NOT_FINITE (q or a hull
   coordinate), SAMS_BUFFER_RADIUS_NEGATIVE (q < 0) or SAMS_SCAN_OVERFLOW (d_j beyond 2^20 units). */
sams_status sams_sampling(const sams_vehicle* vehicle, const sams_vec2* hull, int32_t hull_count, float q,
                          sams_sampling_vertex* work, int32_t work_capacity, int32_t* scan,
                          int32_t scan_capacity, sams_diagnostic* why);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* SAMS_SAMS_H */
