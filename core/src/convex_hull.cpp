// SPDX-License-Identifier: MIT
// The float instantiations of the convex hull and its prefilter.
#include "sams/convex_hull.hpp"

namespace sams {
template Status convex_hull<float>(std::span<const Vec2>, std::span<Vec2>, std::span<Vec2>, std::int32_t*);
template Status hull_prefilter<float>(std::span<const Vec2>, std::span<Vec2>, std::int32_t*);
}  // namespace sams
