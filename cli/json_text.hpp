// SPDX-License-Identifier: MIT
// How the JSON readers of the CLI (the vehicle file, the replay cases) name values in messages.
#pragma once

#include <algorithm>
#include <cstddef>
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
  constexpr std::size_t kCut = 44;  // characters kept when the quoted text is longer than 48
  const bool plain =
      std::all_of(s.begin(), s.end(), [](char c) { return c >= 0x20 && c < 0x7f && c != '"' && c != '\\'; });
  std::string text;
  if (plain) {  // nothing to escape: no DOM and no serializer (a fuzzer meets many unknown keys)
    const bool cut = s.size() + 2 > 48;
    text.reserve(cut ? 48 : s.size() + 2);
    text += '"';
    text.append(cut ? s.substr(0, kCut - 1) : s);
    text += cut ? "...\"" : "\"";
    return text;
  }
  text = nlohmann::json(std::string(s)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() > 48) {
    text = text.substr(0, kCut) + "...\"";
  }
  return text;
}

/// What a JSON string value is, for messages.
inline std::string what_string(std::string_view s) { return "the string " + json_quoted(s); }

/// An array or object by the number of its direct elements (members), for messages.
inline std::string what_container(bool array, std::size_t size) {
  return array ? "an array of " + std::to_string(size) + (size == 1 ? " element" : " elements")
               : "an object with " + std::to_string(size) + (size == 1 ? " member" : " members");
}

/// What a JSON value is, for messages. Never dumps a container: nesting may be deep.
inline std::string what_is(const nlohmann::json& j) {
  using value_t = nlohmann::json::value_t;
  switch (j.type()) {
    case value_t::array: return what_container(true, j.size());
    case value_t::object: return what_container(false, j.size());
    case value_t::string: return what_string(j.get_ref<const std::string&>());
    case value_t::boolean: return j.get<bool>() ? "true" : "false";
    case value_t::null: return "null";
    case value_t::number_float: return "the number " + format_number(j.get<double>());
    default: return "the number " + j.dump();
  }
}

}  // namespace sams::cli
