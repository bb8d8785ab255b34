// SPDX-License-Identifier: MIT
// The float instantiation of step 3*.
#include "sams/sampling.hpp"

namespace sams {
template Status sampling<float>(const PreparedScannerT<float>&, std::span<const Vec2>, const float&,
                                std::span<SamplingVertexOf<float>>, std::span<std::int32_t>, Diagnostic*);
}  // namespace sams
