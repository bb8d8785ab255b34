// SPDX-License-Identifier: MIT
// The host side of board.hpp: stdout, no counters (the host's figures come from callgrind).
#include <cstdio>

#include "board.hpp"

namespace sams::target {

void board_write(const char* text) { std::fputs(text, stdout); }
std::uint64_t board_instructions() { return 0; }
std::uint32_t board_measure_stack(void (*fn)(void*), void* arg) {
  fn(arg);
  return 0;
}
const char* board_name() { return "host"; }

}  // namespace sams::target

int main() { return sams::target::run_fixed_scenes(); }
