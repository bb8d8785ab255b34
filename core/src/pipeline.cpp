// SPDX-License-Identifier: MIT
// The float instantiation of the whole cycle.
#include "sams/pipeline.hpp"

namespace sams {
template Status compute_zone<float>(const Vehicle&, const VelocityBox&, const ZoneBuffers&, Zone*,
                                    Diagnostic*);
}  // namespace sams
