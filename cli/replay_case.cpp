// SPDX-License-Identifier: MIT
#include "replay_case.hpp"
#include "config_schema.hpp"
#include "json_numbers.hpp"
#include "json_text.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <memory>
#include <set>

#include <nlohmann/json.hpp>

#include "judge/fuzz_record.hpp"

namespace sams::cli {
namespace {

using json = nlohmann::json;

/// nlohmann reads "-0" as the integer 0 and drops the sign, which a float -0.0 printed with %.9g
/// needs: every number token "-0" outside strings becomes "-0.0" (read as the double -0.0).
std::string keep_negative_zero(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 16);
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    out += c;
    if (in_string) {
      if (c == '\\' && i + 1 < text.size()) {
        out += text[++i];
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '-' && i + 1 < text.size() && text[i + 1] == '0') {
      const char next = i + 2 < text.size() ? text[i + 2] : ' ';
      if (next == ',' || next == ']' || next == '}' || next == ' ' || next == '\t' || next == '\n' || next == '\r') {
        out += "0.0";
        ++i;
      }
    }
  }
  return out;
}

/// Walks the JSON of a property case or a reference Input; the first problem is kept.
class Reader {
 public:
  explicit Reader(const std::string& origin) : origin_(origin) {}

  std::optional<Failure> failure;

  bool fail(const char* st, const std::string& text) {
    failure = Failure{st, std::string(st) + ": " + origin_ + ": " + text + "."};
    return false;
  }

  bool object(const json& j, const std::string& path, std::initializer_list<std::string_view> required,
              std::initializer_list<std::string_view> optional) {
    if (!j.is_object()) {
      return fail(status::kFieldWrongType, path + " must be an object, but it is " + what_is(j));
    }
    for (const auto& [key, value] : j.items()) {
      bool known = false;
      for (const auto list : {required, optional}) {
        for (const std::string_view name : list) {
          known = known || key == name;
        }
      }
      if (!known) {
        return fail(status::kFieldUnknown, "field " + json_quoted(key) + " in " + path + " is not known");
      }
    }
    for (const std::string_view name : required) {
      if (!j.contains(name)) {
        return fail(status::kFieldMissing, path + " has no field \"" + std::string(name) + "\", which is required");
      }
    }
    return true;
  }

  bool tuple(const json& j, const std::string& path, std::size_t size, const char* form) {
    if (!j.is_array()) {
      return fail(status::kFieldWrongType, path + " must be an array " + form + ", but it is " + what_is(j));
    }
    if (j.size() != size) {
      return fail(status::kFieldWrongLength, path + " must have " + std::to_string(size) + " elements " + form +
                                                 ", but it has " + std::to_string(j.size()));
    }
    return true;
  }

  bool number(const json& j, const std::string& path, float* out) {
    const std::optional<ReadError> e = read_float32(j, path, out, true);
    return !e || fail(e->status, e->text);
  }

  bool int32(const json& j, const std::string& path, std::int32_t* out) {
    const std::optional<ReadError> e = read_int32(j, path, out);
    return !e || fail(e->status, e->text);
  }

  bool pair(const json& j, const std::string& path, float* a, float* b) {
    return tuple(j, path, 2, "[lo, hi]") && number(j[0], path + "[0]", a) && number(j[1], path + "[1]", b);
  }

  /// j[field]: an array of pairs [a, b] (`form`), read into T's members a and b.
  template <class T>
  bool points(const json& j, const std::string& prefix, const char* field, const char* form, const char* a_name,
              const char* b_name, float T::*a, float T::*b, std::vector<T>* out) {
    const json& array = j[field];
    if (!array.is_array()) {
      return fail(status::kFieldWrongType, prefix + field + " must be an array, but it is " + what_is(array));
    }
    for (std::size_t i = 0; i < array.size(); ++i) {
      const std::string at = prefix + field + "[" + std::to_string(i) + "]";
      T p{};
      if (!tuple(array[i], at, 2, form) || !number(array[i][0], at + a_name, &(p.*a)) ||
          !number(array[i][1], at + b_name, &(p.*b))) {
        return false;
      }
      out->push_back(p);
    }
    return true;
  }

  /// The SPEC §5 vehicle fields of `j` (which may hold others, already checked by the caller).
  bool vehicle(const json& j, const std::string& prefix, ReplayCase* out) {
    if (!points(j, prefix, "shape", "[x, y]", ".x", ".y", &Vec2::x, &Vec2::y, &out->shape) ||
        !points(j, prefix, "braking", "[v, s]", ".v", ".s", &BrakingMeasurement::v, &BrakingMeasurement::s,
                &out->braking)) {
      return false;
    }
    if (!number(j["latency"], prefix + "latency", &out->latency)) {
      return false;
    }
    if (j.contains("arc_segments") && !int32(j["arc_segments"], prefix + "arc_segments", &out->arc_segments)) {
      return false;
    }
    if (!physics(j, prefix, out)) {
      return false;
    }
    if (!j.contains("scanner")) {
      return true;
    }
    const json& sc = j["scanner"];
    const std::string p = prefix + "scanner";
    ScannerConfig& c = out->scanner;
    out->has_scanner = true;
    return object(sc, p, {"pose", "fov", "sectors", "unit"}, {}) && tuple(sc["pose"], p + ".pose", 3, "[x, y, theta]") &&
           number(sc["pose"][0], p + ".pose[0]", &c.x) && number(sc["pose"][1], p + ".pose[1]", &c.y) &&
           number(sc["pose"][2], p + ".pose[2]", &c.theta) && pair(sc["fov"], p + ".fov", &c.fov_min, &c.fov_max) &&
           int32(sc["sectors"], p + ".sectors", &c.sectors) && number(sc["unit"], p + ".unit", &c.unit);
  }

  /// `physics` as the core takes it (explicit inertia and centroid: a case records what the core
  /// got), and `braking_model`. A brake kind is one of the four names, or an integer kind value
  /// (a case may hold one that is none of them: the core refuses it).
  bool physics(const json& j, const std::string& prefix, ReplayCase* out) {
    if (j.contains("braking_model")) {
      const json& m = j["braking_model"];
      if (!m.is_string() || (m != "paper" && m != "physics")) {
        return fail(m.is_string() ? status::kBrakingModelUnknown : status::kFieldWrongType,
                    prefix + "braking_model must be \"paper\" or \"physics\", but it is " + what_is(m));
      }
      out->paper_braking_model = m == "paper";
    }
    if (!j.contains("physics")) {
      return true;
    }
    const json& ph = j["physics"];
    const std::string p = prefix + "physics";
    out->has_physics = true;
    if (!object(ph, p, {"mass", "brakes", "inertia", "centroid"}, {}) || !number(ph["mass"], p + ".mass", &out->mass) ||
        !number(ph["inertia"], p + ".inertia", &out->inertia) ||
        !tuple(ph["centroid"], p + ".centroid", 2, "[x, y]") ||
        !number(ph["centroid"][0], p + ".centroid[0]", &out->centroid.x) ||
        !number(ph["centroid"][1], p + ".centroid[1]", &out->centroid.y)) {
      return false;
    }
    const json& brakes = ph["brakes"];
    if (!brakes.is_array()) {
      return fail(status::kFieldWrongType, p + ".brakes must be an array, but it is " + what_is(brakes));
    }
    for (std::size_t i = 0; i < brakes.size(); ++i) {
      const std::string at = p + ".brakes[" + std::to_string(i) + "]";
      const json& b = brakes[i];
      Brake brake;
      if (!object(b, at, {"at", "kind", "c"}, {}) || !tuple(b["at"], at + ".at", 2, "[x, y]") ||
          !number(b["at"][0], at + ".at.x", &brake.at.x) || !number(b["at"][1], at + ".at.y", &brake.at.y) ||
          !brake_kind(b["kind"], at + ".kind", &brake.kind) || !number(b["c"], at + ".c", &brake.c)) {
        return false;
      }
      out->brakes.push_back(brake);
    }
    return true;
  }

  bool brake_kind(const json& j, const std::string& path, BrakeKind* out) {
    const auto& kNames = schema::kBrakeKinds;
    if (j.is_string()) {
      for (std::size_t k = 0; k < kNames.size(); ++k) {
        if (j.get_ref<const std::string&>() == kNames[k]) {
          *out = static_cast<BrakeKind>(k);
          return true;
        }
      }
      return fail(status::kBrakeKindUnknown, path + " = " + what_is(j) + " is not a brake kind");
    }
    if (j.is_number_integer() && j.get<std::int64_t>() >= 0 && j.get<std::int64_t>() <= 255) {
      *out = static_cast<BrakeKind>(j.get<std::int64_t>());
      return true;
    }
    return fail(status::kFieldWrongType, path + " must be a brake kind (a name or 0-255), but it is " + what_is(j));
  }

  bool property_case(const json& j, ReplayCase* out) {
    out->format = "property";
    if (!object(j, "the property case", {"shape", "braking", "latency", "velocity"},
                {"arc_segments", "scanner", "physics", "braking_model", "property"})) {
      return false;
    }
    if (j.contains("property")) {
      if (!j["property"].is_string()) {
        return fail(status::kFieldWrongType, "property must be a string, but it is " + what_is(j["property"]));
      }
      out->name = j["property"].get<std::string>();
    }
    const json& v = j["velocity"];
    return vehicle(j, "", out) && object(v, "velocity", {"v", "w"}, {}) &&
           pair(v["v"], "velocity.v", &out->box.v_min, &out->box.v_max) &&
           pair(v["w"], "velocity.w", &out->box.w_min, &out->box.w_max);
  }

  bool reference_input(const json& j, ReplayCase* out) {
    out->format = "reference_input";
    if (!object(j, "the reference Input", {"config", "v", "w"}, {"name"})) {
      return false;
    }
    if (j.contains("name")) {
      if (!j["name"].is_string()) {
        return fail(status::kFieldWrongType, "name must be a string, but it is " + what_is(j["name"]));
      }
      out->name = j["name"].get<std::string>();
    }
    return object(j["config"], "config", {"shape", "braking", "latency"},
                  {"arc_segments", "scanner", "physics", "braking_model"}) &&
           vehicle(j["config"], "config.", out) && pair(j["v"], "v", &out->box.v_min, &out->box.v_max) &&
           pair(j["w"], "w", &out->box.w_min, &out->box.w_max);
  }

 private:
  std::string origin_;
};

bool is_binary(const std::string& bytes) {
  for (const char c : bytes) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 && u != '\t' && u != '\n' && u != '\r') {
      return true;
    }
  }
  return false;
}

void decode_record(const std::string& bytes, ReplayCase* out) {
  judge::ZoneInput in;
  judge::decode_zone(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), &in);
  out->format = "fuzz_zone_record";
  static_cast<reference::OwnedConfig&>(*out) = reference::OwnedConfig::from(in.config);
  out->box = in.box;
  constexpr std::size_t record = judge::Layout::kRecordSize;
  if (bytes.size() > record) {
    out->note = std::to_string(bytes.size() - record) + " bytes beyond the " + std::to_string(record) +
                "-byte record are ignored, as decode_zone does";
  } else if (bytes.size() < record) {
    out->note = "a short record: the missing " + std::to_string(record - bytes.size()) +
                " bytes read as zeros, as decode_zone does";
  }
}

}  // namespace

std::optional<Failure> load_replay_case(const std::string& path, ReplayCase* out) {
  const std::string origin = json(path).dump(-1, ' ', false, json::error_handler_t::replace);
  const auto unreadable = [&origin](const char* why) {
    return Failure{status::kCaseFileUnreadable,
                   std::string(status::kCaseFileUnreadable) + ": " + origin + ": cannot read the file: " + why + "."};
  };
  std::string bytes;
  if (const std::optional<std::string> why = read_text_file(path, kMaxCaseBytes, &bytes)) {
    if (*why != kFileTooLargeReason) return unreadable(why->c_str());
    return Failure{status::kCaseFileTooLarge, std::string(status::kCaseFileTooLarge) + ": " + origin +
                                                  ": the file is larger than " + std::to_string(kMaxCaseBytes) + " bytes."};
  }
  return parse_replay_case(bytes, origin, out);
}

std::optional<Failure> parse_replay_case(const std::string& bytes, const std::string& origin, ReplayCase* out) {
  ReplayCase c;
  c.bytes = bytes.size();
  if (bytes.empty()) {
    return Failure{status::kCaseFileEmpty, std::string(status::kCaseFileEmpty) + ": " + origin +
                                               ": the file is empty (neither a JSON case nor a zone record)."};
  }
  if (is_binary(bytes)) {
    decode_record(bytes, &c);
    *out = std::move(c);
    return std::nullopt;
  }
  // Text: one JSON object. Duplicate keys are refused (the parser would keep the last silently).
  std::vector<std::set<std::string>> keys;
  std::string duplicate;
  const json::parser_callback_t track = [&keys, &duplicate](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) {
      keys.emplace_back();
    } else if (event == json::parse_event_t::object_end && !keys.empty()) {
      keys.pop_back();
    } else if (event == json::parse_event_t::key && !keys.empty() &&
               !keys.back().insert(parsed.get<std::string>()).second && duplicate.empty()) {
      duplicate = parsed.get<std::string>();
    }
    return true;
  };
  json j;
  try {
    j = json::parse(keep_negative_zero(bytes), track);
  } catch (const json::exception& e) {
    std::string what = e.what();
    if (const auto end = what.find("] "); end != std::string::npos) {
      what.erase(0, end + 2);
    }
    const char* st = e.id == 406 ? status::kValueNotFloat32 : status::kJsonSyntax;
    return Failure{st, std::string(st) + ": " + origin + ": " + what + "."};
  }
  if (!duplicate.empty()) {
    return Failure{status::kFieldDuplicate, std::string(status::kFieldDuplicate) + ": " + origin + ": field " +
                                                json_quoted(duplicate) + " appears twice in one object."};
  }
  Reader reader(origin);
  bool ok = false;
  if (j.is_object() && j.contains("config")) {
    ok = reader.reference_input(j, &c);
  } else if (j.is_object() && j.contains("velocity")) {
    ok = reader.property_case(j, &c);
  } else {
    return Failure{status::kCaseFormatUnknown,
                   std::string(status::kCaseFormatUnknown) + ": " + origin + ": " + what_is(j) +
                       " is neither a property case (SPEC §5 fields, \"velocity\", \"property\") nor a reference "
                       "Input ({\"name\", \"config\", \"v\", \"w\"}) nor a binary zone record."};
  }
  if (!ok) {
    return reader.failure;
  }
  *out = std::move(c);
  return std::nullopt;
}

}  // namespace sams::cli
