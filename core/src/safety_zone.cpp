// SPDX-License-Identifier: MIT
// The float instantiation of step 2 and step 2*.
#include "sams/safety_zone.hpp"

namespace sams {
template Status safety_zone<float>(const Vehicle&, const BrakingConfig&, std::span<Vec2>, std::int32_t*,
                                   Diagnostic*);
template Status safety_zone_interval<float>(const Vehicle&, const BrakingBox&, std::span<Vec2>,
                                            std::int32_t*, BufferRadius*, Diagnostic*);
template Vec2 apply_motion<float>(const float&, const float&, const Vec2&);
}  // namespace sams
