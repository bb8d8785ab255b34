// SPDX-License-Identifier: MIT
// The float instantiation of the convex hull.
#include "sams/convex_hull.hpp"

namespace sams {
template Status convex_hull<float>(std::span<const Vec2>, std::span<Vec2>, std::span<Vec2>, std::int32_t*);
}  // namespace sams
