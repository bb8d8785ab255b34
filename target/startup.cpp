// SPDX-License-Identifier: MIT
// Bare-metal start of the fixed-scene program on QEMU's mps2-an386 (Cortex-M4F) and mps2-an500
// (Cortex-M7): vector table, reset (FPU on, .data copied, .bss zeroed, constructors), the
// board.hpp services over semihosting and SysTick, and exit through semihosting so that QEMU's
// exit status is the program's. Every fault ends the run with a failing status, never a hang.
#include <cstdint>

#include "board.hpp"

extern "C" {
extern std::uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[];
extern std::uint32_t __stack_limit[], __stack_top[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
[[noreturn]] void sams_reset();
[[noreturn]] void sams_fault();
[[noreturn]] void sams_fault_report(const std::uint32_t* frame);
[[noreturn]] void sams_start();
}

namespace {

// Semihosting (ARM "Semihosting for AArch32 and AArch64"): BKPT 0xAB, operation in r0, argument in r1.
constexpr std::uint32_t kSysWrite0 = 0x04;
constexpr std::uint32_t kSysExit = 0x18;
constexpr std::uint32_t kApplicationExit = 0x20026;   // QEMU exits 0
constexpr std::uint32_t kRunTimeErrorUnknown = 0x20023;  // QEMU exits 1

std::uint32_t semihost(std::uint32_t op, const void* arg) {
  register std::uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

[[noreturn]] void exit_with(bool ok) {
  // For AArch32 SYS_EXIT takes the reason itself in r1, not a pointer to it.
  semihost(kSysExit, reinterpret_cast<const void*>(static_cast<std::uintptr_t>(ok ? kApplicationExit : kRunTimeErrorUnknown)));
  for (;;) {
  }
}

// SysTick (ARMv7-M): counts down from RVR at the processor clock. QEMU with -icount shift=0 runs
// one instruction per virtual nanosecond, so a tick is a fixed number of instructions, which
// calibrate() measures on a loop of known length.
volatile std::uint32_t& kSysTickCsr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E010u);
volatile std::uint32_t& kSysTickRvr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E014u);
volatile std::uint32_t& kSysTickCvr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E018u);
constexpr std::uint32_t kTickMask = 0xFFFFFFu;

std::uint64_t g_ticks = 0;  // ticks before the last read (extends the 24-bit counter)
std::uint32_t g_last = 0;
std::uint32_t g_instructions_per_tick = 1;

std::uint64_t ticks() {
  // Reads must come at least once per 2^24 ticks (~670 M instructions at 40 per tick): the
  // program reads around every call it measures, which are far shorter.
  const std::uint32_t now = kSysTickCvr & kTickMask;
  g_ticks += (g_last - now) & kTickMask;
  g_last = now;
  return g_ticks;
}

// 2 instructions per iteration (subs, bne), `count` iterations.
[[gnu::noinline]] void spin(std::uint32_t count) {
  asm volatile(
      "1: subs %0, %0, #1\n"
      "   bne 1b\n"
      : "+r"(count)
      :
      : "cc");
}

void calibrate() {
  kSysTickRvr = kTickMask;
  kSysTickCvr = 0;
  kSysTickCsr = 5;  // enable, processor clock, no interrupt
  g_last = kSysTickCvr & kTickMask;
  constexpr std::uint32_t kIterations = 1000000;
  const std::uint64_t t0 = ticks();
  spin(kIterations);
  const std::uint64_t t1 = ticks();
  const std::uint64_t elapsed = t1 - t0;
  // Nearest integer of 2 N / ticks: the loop's few instructions of call overhead vanish in 2 M.
  g_instructions_per_tick =
      elapsed == 0 ? 1 : static_cast<std::uint32_t>((2ull * kIterations + elapsed / 2) / elapsed);
}

constexpr std::uint32_t kPaint = 0x5A5A5A5Au;

}  // namespace

namespace sams::target {

void board_write(const char* text) { semihost(kSysWrite0, text); }

std::uint64_t board_instructions() { return ticks() * g_instructions_per_tick; }

const char* board_name() {
#if defined(SAMS_TARGET_M7)
  return "mps2-an500 (Cortex-M7)";
#else
  return "mps2-an386 (Cortex-M4F)";
#endif
}

std::uint32_t board_measure_stack(void (*fn)(void*), void* arg) {
  std::uint32_t* sp = nullptr;
  asm volatile("mov %0, sp" : "=r"(sp));
  // Below sp nothing is live (no red zone on ARM, interrupts are off): paint all of it, through
  // a volatile pointer so that the loop does not become a call to memset, whose own frame would
  // lie in the painted range.
  for (volatile std::uint32_t* p = __stack_limit; p < sp; ++p) *p = kPaint;
  asm volatile("" ::: "memory");
  fn(arg);
  asm volatile("" ::: "memory");
  const std::uint32_t* lowest = __stack_limit;
  while (lowest < sp && *lowest == kPaint) ++lowest;
  // A stack that reached its limit is an overflow, not a measurement: report it as the whole stack.
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(sp) - reinterpret_cast<std::uintptr_t>(lowest));
}

}  // namespace sams::target

extern "C" {

void sams_start() {
  for (std::uint32_t *src = __data_load, *dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = __bss_start; dst < __bss_end;) *dst++ = 0;
  for (auto** f = __init_array_start; f < __init_array_end; ++f) (*f)();
  calibrate();
  char line[] = "# instructions_per_tick 0000000000\n";
  std::uint32_t v = g_instructions_per_tick;
  for (int i = 33; i >= 24; --i, v /= 10) line[i] = static_cast<char>('0' + v % 10);
  sams::target::board_write(line);
  exit_with(sams::target::run_fixed_scenes() == 0);
}

// The exception frame's pc and the configurable fault status, to find a fault without a debugger.
[[noreturn]] void sams_fault_report(const std::uint32_t* frame) {
  char line[] = "# FAULT pc 00000000 cfsr 00000000\n";
  const std::uint32_t pc = frame[6];
  const std::uint32_t cfsr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED28u);
  for (int i = 0; i < 8; ++i) {
    line[11 + i] = "0123456789abcdef"[(pc >> (28 - 4 * i)) & 0xFu];
    line[25 + i] = "0123456789abcdef"[(cfsr >> (28 - 4 * i)) & 0xFu];
  }
  sams::target::board_write(line);
  exit_with(false);
}

[[gnu::naked]] void sams_fault() { asm volatile("mov r0, sp\nb sams_fault_report\n"); }

// Reset: the FPU must be on before any compiled code runs (hard-float code may touch s0-s31
// anywhere), so this part is assembly. CPACR (0xE000ED88) bits 20-23: full access to CP10/CP11.
[[gnu::naked]] void sams_reset() {
  asm volatile(
      "ldr r0, =0xE000ED88\n"
      "ldr r1, [r0]\n"
      "orr r1, r1, #(0xF << 20)\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "b sams_start\n");
}

// The ARMv7-M vector table: initial sp, reset, then every exception to sams_fault (16 system
// entries plus a few external interrupts; none is enabled).
using Handler = void (*)();
[[gnu::section(".vectors"), gnu::used]] const Handler sams_vectors[32] = {
    reinterpret_cast<Handler>(__stack_top), sams_reset,  sams_fault, sams_fault, sams_fault, sams_fault,
    sams_fault, sams_fault, sams_fault, sams_fault, sams_fault, sams_fault, sams_fault, sams_fault,
    sams_fault, sams_fault, sams_fault, sams_fault, sams_fault, sams_fault, sams_fault, sams_fault,
    sams_fault, sams_fault, sams_fault, sams_fault, sams_fault, sams_fault, sams_fault, sams_fault,
    sams_fault, sams_fault};

}  // extern "C"
