// SPDX-License-Identifier: MIT
// Float generators RapidCheck lacks (its arbitrary<float> never yields NaN, inf or subnormals,
// and gen::inRange is integer-only and size-dependent: every range here is resized to full size).
#pragma once

#include <rapidcheck.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace sams::gen {

/// An integer uniform in [lo, hi) at every size (gen::inRange alone is scaled by the size, which
/// skews small tests towards lo); shrinks towards lo.
template <class T = int>
rc::Gen<T> in_range(T lo, T hi) {
  return rc::gen::resize(100, rc::gen::inRange<T>(lo, hi));
}

/// Uniform in [lo, hi] on a grid of 2^24 steps; shrinks towards lo.
inline rc::Gen<float> uniform(float lo, float hi) {
  return rc::gen::map(rc::gen::resize(100, rc::gen::inRange<std::int32_t>(0, (1 << 24) + 1)), [lo, hi](std::int32_t k) {
    const double t = static_cast<double>(k) / static_cast<double>(1 << 24);
    return static_cast<float>(static_cast<double>(lo) + (static_cast<double>(hi) - lo) * t);
  });
}

/// Log-uniform in [lo, hi], 0 < lo < hi; shrinks towards lo.
inline rc::Gen<float> log_uniform(float lo, float hi) {
  return rc::gen::map(uniform(0.0f, 1.0f), [lo, hi](float t) {
    return static_cast<float>(std::exp(std::log(static_cast<double>(lo)) +
                                       (std::log(static_cast<double>(hi)) - std::log(static_cast<double>(lo))) * t));
  });
}

/// A float from raw bits: every pattern, NaN and inf included.
inline rc::Gen<float> raw_float() {
  return rc::gen::map(rc::gen::arbitrary<std::uint32_t>(), [](std::uint32_t bits) {
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
  });
}

/// The values that break float code: ±0, subnormals, FLT_MIN, FLT_MAX and their neighbours,
/// NaN, ±inf, and each domain limit of SPEC §3 one ulp inside and outside.
inline const std::vector<float>& special_floats() {
  static const std::vector<float> values = [] {
    std::vector<float> v = {0.0f, -0.0f, std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(),
                            FLT_MIN, -FLT_MIN, std::nextafter(FLT_MIN, 0.0f), FLT_MAX, -FLT_MAX,
                            std::nextafter(FLT_MAX, 0.0f), std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::signaling_NaN(), std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity()};
    for (float limit : {100.0f, 30.0f, 20.0f, 1000.0f, 10.0f, 1e-6f, 1.0f, 3.14159265f, 45.0f}) {
      for (float sign : {1.0f, -1.0f}) {
        const float x = sign * limit;
        v.push_back(x);
        v.push_back(std::nextafter(x, std::numeric_limits<float>::infinity()));
        v.push_back(std::nextafter(x, -std::numeric_limits<float>::infinity()));
      }
    }
    return v;
  }();
  return values;
}

inline rc::Gen<float> adversarial_float() {
  return rc::gen::weightedOneOf<float>({{3, rc::gen::elementOf(special_floats())}, {1, raw_float()}});
}

}  // namespace sams::gen
