// SPDX-License-Identifier: MIT
// The "LO:HI" intervals of --v and --w (config_json.hpp).
#include "config_json.hpp"
#include "json_text.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace sams::cli {
namespace {

std::optional<Failure> parse_bound(std::string_view text, const std::string& option, const char* end,
                                   float* out) {
  const std::string where = option + " " + end;
  if (text.empty()) {
    return Failure{status::kArgumentInvalid,
                   std::string(status::kArgumentInvalid) + ": " + where + " is empty; write LO:HI, e.g. 1.9:2.1."};
  }
  if (text.size() > 1 && text[0] == '+' && text[1] != '-') {
    text.remove_prefix(1);  // from_chars takes no '+'
  }
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec == std::errc::result_out_of_range) {
    return Failure{status::kArgumentNotFloat32, std::string(status::kArgumentNotFloat32) + ": " + where +
                                                    " = " + std::string(text) + " is beyond the float32 range."};
  }
  if (ec != std::errc{} || ptr != text.data() + text.size()) {
    return Failure{status::kArgumentInvalid, std::string(status::kArgumentInvalid) + ": " + where + " = " +
                                                 json_quoted(text) + " is not a decimal number."};
  }
  if (!std::isfinite(v)) {
    const char* name = status_name(Status::value_not_finite);
    return Failure{name, std::string(name) + ": " + where + " = " + std::string(text) + " is not a finite number."};
  }
  if (std::fabs(v) > kFloatMax) {
    return Failure{status::kArgumentNotFloat32, std::string(status::kArgumentNotFloat32) + ": " + where +
                                                    " = " + std::string(text) + " is beyond the float32 range."};
  }
  *out = static_cast<float>(v);
  return std::nullopt;
}

}  // namespace

std::optional<Failure> parse_interval(std::string_view text, const std::string& option, float* lo, float* hi) {
  const auto colon = text.find(':');
  if (colon == std::string_view::npos || text.find(':', colon + 1) != std::string_view::npos) {
    return Failure{status::kArgumentInvalid, std::string(status::kArgumentInvalid) + ": " + option + " = " +
                                                 json_quoted(text) + " must be two numbers LO:HI, e.g. 1.9:2.1."};
  }
  if (auto f = parse_bound(text.substr(0, colon), option, "lower end", lo)) {
    return f;
  }
  return parse_bound(text.substr(colon + 1), option, "upper end", hi);
}

}  // namespace sams::cli
