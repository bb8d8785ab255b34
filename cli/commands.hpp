// SPDX-License-Identifier: MIT
// The subcommands; each lives in its own cmd_*.cpp and is registered in main.cpp's table.
#pragma once

#include <span>
#include <string_view>

namespace sams::cli {

int run_zone(std::span<const std::string_view> args);
int run_bench(std::span<const std::string_view> args);
int run_compare(std::span<const std::string_view> args);
int run_replay(std::span<const std::string_view> args);
int run_evidence(std::span<const std::string_view> args);
int run_simulate(std::span<const std::string_view> args);
int run_export(std::span<const std::string_view> args);

}  // namespace sams::cli
