// SPDX-License-Identifier: MIT
// The number rules both JSON readers of the CLI apply (the vehicle file, the replay cases): a
// float32 field is a JSON number within float32's range, an int32 field an integral number
// within int32's. Each returns the status and sentence of the first rule broken, or nothing.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "config_json.hpp"
#include "json_text.hpp"

namespace sams::cli {

struct ReadError {
  const char* status;
  std::string text;  ///< the sentence, without the file's prefix
};

// The check_ functions judge the value alone: their `text` continues after the field's path, so
// that a reader can build the path only when a rule is broken (the vehicle reader allocates
// nothing per value). The read_ functions put the path in front.

/// A float32 field that holds `what` (a what_is() description) instead of a number.
inline ReadError float32_wrong_type(const std::string& what, bool specials) {
  const char* rule = specials ? " must be a number (or \"NaN\", \"inf\", \"-inf\")" : " must be a number";
  return ReadError{status::kFieldWrongType, rule + (", but it is " + what)};
}

/// An int32 field that holds `what` instead of a number.
inline ReadError int32_wrong_type(const std::string& what) {
  return ReadError{status::kFieldWrongType, " must be an integer, but it is " + what};
}

/// `specials`: the replay cases may also write "NaN", "inf" and "-inf" (a shrunk case can hold
/// them); a vehicle file may not.
inline std::optional<ReadError> check_float32(const nlohmann::json& j, float* out, bool specials) {
  if (specials && j.is_string()) {
    const std::string& s = j.get_ref<const std::string&>();
    if (s == "NaN") {
      *out = std::numeric_limits<float>::quiet_NaN();
      return std::nullopt;
    }
    if (s == "inf" || s == "-inf") {
      *out = s == "inf" ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity();
      return std::nullopt;
    }
  }
  if (!j.is_number()) {
    return float32_wrong_type(what_is(j), specials);
  }
  const double v = j.get<double>();
  if (std::fabs(v) > kFloatMax) {  // the parser has no inf or NaN: |v| is finite here
    return ReadError{status::kValueNotFloat32,
                     " = " + format_number(v) + " is beyond the float32 range of +/-3.40282347e+38"};
  }
  *out = static_cast<float>(v);
  return std::nullopt;
}

/// An integral 8.0 or 1e3 is accepted.
inline std::optional<ReadError> check_int32(const nlohmann::json& j, std::int32_t* out) {
  constexpr auto lo = std::numeric_limits<std::int32_t>::min();
  constexpr auto hi = std::numeric_limits<std::int32_t>::max();
  if (!j.is_number()) {
    return int32_wrong_type(what_is(j));
  }
  const auto value_text = [&j] {  // only for a sentence: dump() allocates
    return " = " + (j.is_number_float() ? format_number(j.get<double>()) : j.dump());
  };
  bool in_range = false;
  if (j.is_number_unsigned()) {
    in_range = j.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi);
  } else if (j.is_number_integer()) {
    const auto v = j.get<std::int64_t>();
    in_range = v >= lo && v <= hi;
  } else {
    const double v = j.get<double>();
    if (v != std::trunc(v)) {
      return ReadError{status::kValueNotInteger, value_text() + " must be an integer"};
    }
    in_range = v >= lo && v <= hi;
  }
  if (!in_range) {
    return ReadError{status::kValueNotInt32, value_text() + " is outside the int32 range"};
  }
  *out = static_cast<std::int32_t>(j.get<double>());
  return std::nullopt;
}

inline std::optional<ReadError> read_float32(const nlohmann::json& j, const std::string& path, float* out,
                                             bool specials) {
  std::optional<ReadError> e = check_float32(j, out, specials);
  if (e) {
    e->text.insert(0, path);
  }
  return e;
}

inline std::optional<ReadError> read_int32(const nlohmann::json& j, const std::string& path, std::int32_t* out) {
  std::optional<ReadError> e = check_int32(j, out);
  if (e) {
    e->text.insert(0, path);
  }
  return e;
}

}  // namespace sams::cli
