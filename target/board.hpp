// SPDX-License-Identifier: MIT
// What the fixed-scene program needs from the machine it runs on: the target (startup.cpp,
// QEMU mps2) or the host (host_board.cpp). The scenes and their outputs are the same code.
#pragma once

#include <cstdint>

namespace sams::target {

/// Writes NUL-terminated text (target: semihosting SYS_WRITE0; host: stdout).
void board_write(const char* text);
/// A free-running instruction count (target: SysTick under qemu -icount, calibrated; host: 0,
/// the host's figure comes from callgrind). Differences are exact multiples of the tick.
std::uint64_t board_instructions();
/// Painted-stack measurement: fills the free stack below this call with a pattern, runs fn(arg),
/// and returns how many bytes below the call fn touched (host: runs fn, returns 0).
std::uint32_t board_measure_stack(void (*fn)(void*), void* arg);
/// Name of the machine in the output's comment lines (not compared).
const char* board_name();

/// The program (fixed_scenes.cpp): 0 when every scene's calls returned safe.
int run_fixed_scenes();

}  // namespace sams::target
