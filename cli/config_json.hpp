// SPDX-License-Identifier: MIT
// The vehicle file of SPEC §5 and the CLI's "LO:HI" intervals, read into owned storage.
// Only syntax, types and representability are checked here; the domain (SPEC §3) is the core's
// job (sams::prepare_vehicle, sams::compute_zone), so that there is one place that decides it.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "reference/owned_config.hpp"
#include "status_names.hpp"
#include "sams/status.hpp"
#include "sams/types.hpp"

namespace sams::cli {

/// A rejected input: the JSON `status` and one sentence (field, index, value) for stderr.
struct Failure {
  std::string status;
  std::string message;
};

/// The status and sentence of a core rejection (sams::status_name, sams::describe).
[[nodiscard]] Failure core_failure(const Diagnostic& diagnostic);

/// A parsed vehicle file. view() points into this object: keep it alive while the view is used.
struct VehicleFile : reference::OwnedConfig {
  [[nodiscard]] VehicleConfig view() const { return config(); }
};

/// Largest vehicle file read (a full-size configuration is a few kB).
inline constexpr std::size_t kMaxFileBytes = 16u << 20;

/// Reads a whole file of at most `limit` bytes into `text`. Returns nullopt when it did; else
/// "too large", or why it could not be read (strerror).
[[nodiscard]] std::optional<std::string> read_text_file(const std::string& path, std::size_t limit, std::string* text);
inline constexpr const char* kFileTooLargeReason = "too large";

/// Reads and parses `path`; `origin` in messages is the path as given.
[[nodiscard]] std::optional<Failure> load_vehicle_file(const std::string& path, VehicleFile* out);

/// Parses JSON text; `origin` names it in messages (a file name).
[[nodiscard]] std::optional<Failure> parse_vehicle_json(std::string_view text, const std::string& origin,
                                                        VehicleFile* out);

/// Parses "LO:HI" (two decimal numbers, finite, representable as float32). LO > HI is accepted
/// here: the core rejects it as velocity_interval_reversed. `option` names it in messages.
[[nodiscard]] std::optional<Failure> parse_interval(std::string_view text, const std::string& option,
                                                    float* lo, float* hi);

/// The input of `zone` and `compare`: the vehicle file and the --v / --w intervals, read in the
/// order the messages expect (intervals first, then the file).
std::optional<Failure> load_case(const std::string& config_path, std::string_view v, std::string_view w,
                                 VehicleFile* file, VelocityBox* velocity);

}  // namespace sams::cli
