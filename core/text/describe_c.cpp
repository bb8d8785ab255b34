// SPDX-License-Identifier: MIT
// sams_describe of the C API (sams/sams.h), in sams_text with the C++ describe it calls.
#include "sams/sams.h"
#include "sams/status.hpp"

extern "C" {

size_t sams_describe(const sams_diagnostic* diagnostic, char* buffer, size_t capacity) {
  const int value = static_cast<int>(diagnostic->status);
  // A value beyond 8 bits would wrap onto a real status; 255 is none (describe says "invalid").
  // NOLINTNEXTLINE(clang-analyzer-optin.core.EnumCastOutOfRange): 255 is the C API's "no status", described as invalid
  const sams::Diagnostic d{static_cast<sams::Status>(value >= 0 && value <= 255 ? value : 255),
                           diagnostic->field, diagnostic->index, diagnostic->member, diagnostic->value,
                           diagnostic->limit};
  return sams::describe(d, buffer, capacity);
}

}  // extern "C"
