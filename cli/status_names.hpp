// SPDX-License-Identifier: MIT
// The CLI's own status names (the JSON `status` of a failure found before or around the core; the
// core's are sams::status_name), all in one place: cli/README.md lists them with their exit codes.
#pragma once

namespace sams::cli::status {

// The command line.
inline constexpr const char* kCommandMissing = "command_missing";
inline constexpr const char* kCommandUnknown = "command_unknown";
inline constexpr const char* kOptionUnknown = "option_unknown";
inline constexpr const char* kOptionMissing = "option_missing";
inline constexpr const char* kOptionRepeated = "option_repeated";
inline constexpr const char* kOptionValueMissing = "option_value_missing";
inline constexpr const char* kOutputUnwritable = "output_unwritable";
inline constexpr const char* kOutputNotFinite = "output_not_finite";
inline constexpr const char* kInternalError = "internal_error";

// The vehicle file and the CLI's intervals (config_json.hpp).
inline constexpr const char* kFileUnreadable = "config_file_unreadable";
inline constexpr const char* kFileTooLarge = "config_file_too_large";
inline constexpr const char* kJsonSyntax = "config_json_syntax";
inline constexpr const char* kFieldMissing = "config_field_missing";
inline constexpr const char* kFieldUnknown = "config_field_unknown";
inline constexpr const char* kFieldDuplicate = "config_field_duplicate";
inline constexpr const char* kFieldWrongType = "config_field_wrong_type";
inline constexpr const char* kFieldWrongLength = "config_field_wrong_length";
inline constexpr const char* kValueNotFloat32 = "config_value_not_float32";
inline constexpr const char* kValueNotInteger = "config_value_not_integer";
inline constexpr const char* kValueNotInt32 = "config_value_not_int32";
inline constexpr const char* kBrakeKindUnknown = "config_brake_kind_unknown";
inline constexpr const char* kBrakingModelUnknown = "config_braking_model_unknown";
inline constexpr const char* kPhysicsMomentsUndefined = "config_physics_moments_undefined";
inline constexpr const char* kArgumentInvalid = "argument_invalid";
inline constexpr const char* kArgumentNotFloat32 = "argument_not_float32";

// Saved cases (replay_case.hpp).
inline constexpr const char* kCaseFileUnreadable = "case_file_unreadable";
inline constexpr const char* kCaseFileTooLarge = "case_file_too_large";
inline constexpr const char* kCaseFileEmpty = "case_file_empty";
inline constexpr const char* kCaseFormatUnknown = "case_format_unknown";

}  // namespace sams::cli::status
