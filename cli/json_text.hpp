// SPDX-License-Identifier: MIT
// How the JSON readers of the CLI (the vehicle file, the replay cases) name values in messages.
#pragma once

#include <cstdio>
#include <limits>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace sams::cli {

inline constexpr double kFloatMax = std::numeric_limits<float>::max();

/// A double as the messages print it: 9 significant digits, enough for any float.
inline std::string format_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

/// A string quoted as JSON, cut to 48 characters.
inline std::string json_quoted(std::string_view s) {
  std::string text =
      nlohmann::json(std::string(s)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() > 48) {
    text = text.substr(0, 44) + "...\"";
  }
  return text;
}

/// What a JSON value is, for messages. Never dumps a container: nesting may be deep.
inline std::string what_is(const nlohmann::json& j) {
  using value_t = nlohmann::json::value_t;
  switch (j.type()) {
    case value_t::array:
      return "an array of " + std::to_string(j.size()) + (j.size() == 1 ? " element" : " elements");
    case value_t::object:
      return "an object with " + std::to_string(j.size()) + (j.size() == 1 ? " member" : " members");
    case value_t::string: return "the string " + json_quoted(j.get_ref<const std::string&>());
    case value_t::boolean: return j.get<bool>() ? "true" : "false";
    case value_t::null: return "null";
    case value_t::number_float: return "the number " + format_number(j.get<double>());
    default: return "the number " + j.dump();
  }
}

}  // namespace sams::cli
