// SPDX-License-Identifier: MIT
// Capacities of the core, fixed by the integrator at build time. Every array of the core's types
// (Vehicle's shape, braking table and sector rays; ZoneStorage) is sized by these, so a
// controller pays only for the vehicle it runs: compile the core and everything that includes
// its headers with the same definitions, e.g. -DSAMS_MAX_SHAPE_POINTS=8 -DSAMS_MAX_SECTORS=540
// (target/firmware/CMakeLists.txt). A capacity is also the domain limit of its input (SPEC §3):
// such a build rejects a larger configuration with the same status (shape_too_large,
// scanner_sectors_out_of_range, ...), naming the build's limit. The defaults are SPEC §3's
// limits; a capacity may only lower its limit, never raise it (the numerical analysis of the
// limits, limits.hpp, covers the defaults).
#pragma once

#ifndef SAMS_MAX_SHAPE_POINTS
#define SAMS_MAX_SHAPE_POINTS 64
#endif
#ifndef SAMS_MAX_MEASUREMENTS
#define SAMS_MAX_MEASUREMENTS 16
#endif
#ifndef SAMS_MAX_ARC_SEGMENTS
#define SAMS_MAX_ARC_SEGMENTS 64
#endif
#ifndef SAMS_MAX_SECTORS
#define SAMS_MAX_SECTORS 4096
#endif

/// Step 3* without its work buffer (1): each hull vertex is derived from the hull where the sweep
/// reads it (ScanPath::wide_streamed), which saves ZoneStorage's K vertices of 64 B (18,944 B for
/// the demo vehicle) and costs instructions (target/README.md gives both). Without a double FPU
/// it also gives up the float filter, which reads the buffer (and its float rays), for the Wide
/// sweep in software. The d_j are the same bit for bit every way.
#ifndef SAMS_SCAN_STREAMED
#define SAMS_SCAN_STREAMED 0
#endif

static_assert(SAMS_SCAN_STREAMED == 0 || SAMS_SCAN_STREAMED == 1, "SAMS_SCAN_STREAMED: 0 or 1");
static_assert(SAMS_MAX_SHAPE_POINTS >= 1 && SAMS_MAX_SHAPE_POINTS <= 64, "SAMS_MAX_SHAPE_POINTS: 1 ... 64");
static_assert(SAMS_MAX_MEASUREMENTS >= 1 && SAMS_MAX_MEASUREMENTS <= 16, "SAMS_MAX_MEASUREMENTS: 1 ... 16");
// At least the default L = 8 (kDefaultArcSegments), which a configuration gets without asking.
static_assert(SAMS_MAX_ARC_SEGMENTS >= 8 && SAMS_MAX_ARC_SEGMENTS <= 64, "SAMS_MAX_ARC_SEGMENTS: 8 ... 64");
static_assert(SAMS_MAX_SECTORS >= 1 && SAMS_MAX_SECTORS <= 4096, "SAMS_MAX_SECTORS: 1 ... 4096");

/// The decimal text of a capacity, for the sentences of diagnostics (core/text/describe.cpp).
#define SAMS_CAPACITY_TEXT_(x) #x
#define SAMS_CAPACITY_TEXT(x) SAMS_CAPACITY_TEXT_(x)
