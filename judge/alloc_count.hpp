// SPDX-License-Identifier: MIT
// DET-1's allocation counter (judge/alloc_count.cpp): an executable that links it has a global
// operator new that counts its calls per thread. Linked by `sams` (replay) and properties_det1.
#pragma once

namespace sams::judge {

/// Global operator new calls in this thread so far.
long allocation_count() noexcept;

}  // namespace sams::judge
