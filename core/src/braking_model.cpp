// SPDX-License-Identifier: MIT
// The float instantiation of step 1 and step 1*.
#include "sams/braking_model.hpp"

namespace sams {
template float characteristic_time<float>(const Vehicle&, const float&);
template Status braking_model<float>(const Vehicle&, const float&, const float&, BrakingConfig*,
                                     Diagnostic*);
template Status braking_model_interval<float>(const Vehicle&, const VelocityBox&, BrakingBox*,
                                              Diagnostic*);
}  // namespace sams
