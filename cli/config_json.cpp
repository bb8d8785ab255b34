// SPDX-License-Identifier: MIT
#include "config_json.hpp"
#include "json_numbers.hpp"
#include "json_text.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <memory>

#include <nlohmann/json.hpp>

namespace sams::cli {
namespace {

using json = nlohmann::json;

std::string with_prefix(const char* status, const std::string& origin, const std::string& text) {
  return std::string(status) + ": " + origin + ": " + text + ".";
}

/// Builds the DOM through nlohmann's SAX interface instead of json::parse, for three things the
/// stock parser hides: duplicate keys (it keeps the last silently, which drops a setting), the
/// byte offset of a number that overflows double, and a parse that never throws.
class DomBuilder final : public nlohmann::json_sax<json> {
 public:
  explicit DomBuilder(const std::string& origin) : origin_(origin) {}

  json root;
  std::optional<Failure> failure;

  bool null() override { return add(json(nullptr)) != nullptr; }
  bool boolean(bool v) override { return add(json(v)) != nullptr; }
  bool number_integer(number_integer_t v) override { return add(json(v)) != nullptr; }
  bool number_unsigned(number_unsigned_t v) override { return add(json(v)) != nullptr; }
  bool number_float(number_float_t v, const string_t&) override { return add(json(v)) != nullptr; }
  bool string(string_t& v) override { return add(json(std::move(v))) != nullptr; }
  bool binary(binary_t& v) override { return add(json::binary(std::move(v))) != nullptr; }
  bool start_object(std::size_t) override { return open(json::object()); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& k) override {
    Frame& top = stack_.back();
    if (top.container->contains(k)) {
      failure = Failure{status::kFieldDuplicate,
                        with_prefix(status::kFieldDuplicate, origin_,
                                    "field " + json_quoted(k) + " appears twice in " + path(false) +
                                        " (the second would silently replace the first)")};
      return false;
    }
    top.key = k;
    return true;
  }

  bool parse_error(std::size_t position, const std::string& token,
                   const nlohmann::detail::exception& ex) override {
    if (ex.id == 406) {  // a number beyond double: certainly beyond float32
      failure = Failure{status::kValueNotFloat32,
                        with_prefix(status::kValueNotFloat32, origin_,
                                    path(true) + " = " + token + " (byte " + std::to_string(position) +
                                        ") is beyond the float32 range of +/-3.40282347e+38")};
      return false;
    }
    std::string what = ex.what();
    if (const auto end = what.find("] "); end != std::string::npos) {
      what.erase(0, end + 2);  // drop "[json.exception.parse_error.101] "
    }
    failure = Failure{status::kJsonSyntax,
                      with_prefix(status::kJsonSyntax, origin_,
                                  what + " (byte " + std::to_string(position) + ")")};
    return false;
  }

 private:
  struct Frame {
    json* container;
    std::string key;
    std::size_t next = 0;  // arrays: elements started so far
  };

  // Pointers stay valid: a container is only appended to while none of its children is open.
  json* add(json value) {
    if (stack_.empty()) {
      root = std::move(value);
      return &root;
    }
    Frame& top = stack_.back();
    if (top.container->is_array()) {
      ++top.next;
      top.container->push_back(std::move(value));
      return &top.container->back();
    }
    json& slot = (*top.container)[top.key];
    slot = std::move(value);
    return &slot;
  }

  bool open(json value) {
    json* j = add(std::move(value));
    stack_.push_back(Frame{j, {}, 0});
    return true;
  }

  bool close() {
    stack_.pop_back();
    return true;
  }

  // Where the parser is; `pending`: at the value that is being read, not the last one finished.
  std::string path(bool pending) const {
    std::string p;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      const Frame& f = stack_[i];
      const bool last = i + 1 == stack_.size();
      if (f.container->is_object()) {
        if (last && !pending) {
          break;
        }
        p += (p.empty() ? "" : ".") + f.key;
      } else {
        const std::size_t index = last && pending ? f.next : f.next - 1;
        p += "[" + std::to_string(index) + "]";
      }
    }
    return p.empty() ? "the top level" : p;
  }

  std::string origin_;
  std::vector<Frame> stack_;
};

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// Walks the DOM along the schema of SPEC §5; the first problem is kept in `failure`.
class Reader {
 public:
  explicit Reader(const std::string& origin) : origin_(origin) {}

  std::optional<Failure> failure;

  bool fail(const char* status, const std::string& text) {
    failure = Failure{status, with_prefix(status, origin_, text)};
    return false;
  }

  bool fail_core(Status st, const char* field, std::size_t size, std::int32_t limit) {
    Diagnostic d{st, field, -1, nullptr, static_cast<double>(size), static_cast<double>(limit)};
    failure = core_failure(d);
    return false;
  }

  /// An object with all `required` members and nothing outside `required` and `optional`.
  bool object(const json& j, const std::string& path, std::initializer_list<std::string_view> required,
              std::initializer_list<std::string_view> optional) {
    if (!j.is_object()) {
      return fail(status::kFieldWrongType, path + " must be an object, but it is " + what_is(j));
    }
    for (const auto& [key, value] : j.items()) {
      bool known = false;
      std::string_view nearest;
      std::size_t best = 3;  // suggest only names within two edits
      for (const auto list : {required, optional}) {
        for (const std::string_view name : list) {
          known = known || key == name;
          if (const std::size_t dist = edit_distance(key, name); dist < best) {
            best = dist;
            nearest = name;
          }
        }
      }
      if (!known) {
        const std::string hint = nearest.empty() ? "" : " (did you mean \"" + std::string(nearest) + "\"?)";
        return fail(status::kFieldUnknown, "field " + json_quoted(key) + " in " + path + " is not known" + hint);
      }
    }
    for (const std::string_view name : required) {
      if (!j.contains(name)) {
        return fail(status::kFieldMissing, path + " has no field \"" + std::string(name) + "\", which is required");
      }
    }
    return true;
  }

  bool array(const json& j, const std::string& path) {
    if (!j.is_array()) {
      return fail(status::kFieldWrongType, path + " must be an array, but it is " + what_is(j));
    }
    return true;
  }

  bool tuple(const json& j, const std::string& path, std::size_t size, const char* form) {
    if (!array(j, path)) {
      return false;
    }
    if (j.size() != size) {
      return fail(status::kFieldWrongLength,
                  path + " must have " + std::to_string(size) + " elements " + form + ", but it has " +
                      std::to_string(j.size()));
    }
    return true;
  }

  bool number(const json& j, const std::string& path, float* out) {
    const std::optional<ReadError> e = read_float32(j, path, out, false);
    return !e || fail(e->status, e->text);
  }

  bool int32(const json& j, const std::string& path, std::int32_t* out) {
    const std::optional<ReadError> e = read_int32(j, path, out);
    return !e || fail(e->status, e->text);
  }

  bool vehicle(const json& root, VehicleFile* out) {
    if (!object(root, "the vehicle configuration", {"shape", "braking", "latency"}, {"arc_segments", "scanner"})) {
      return false;
    }
    const json& shape = root["shape"];
    if (!array(shape, "shape")) {
      return false;
    }
    // Sizes first: the core's limits bound the work done on a malformed file.
    if (shape.size() > static_cast<std::size_t>(kMaxShapePoints)) {
      return fail_core(Status::shape_too_large, "shape", shape.size(), kMaxShapePoints);
    }
    for (std::size_t i = 0; i < shape.size(); ++i) {
      const std::string at = "shape[" + std::to_string(i) + "]";
      Vec2 p;
      if (!tuple(shape[i], at, 2, "[x, y]") || !number(shape[i][0], at + ".x", &p.x) ||
          !number(shape[i][1], at + ".y", &p.y)) {
        return false;
      }
      out->shape.push_back(p);
    }
    const json& braking = root["braking"];
    if (!array(braking, "braking")) {
      return false;
    }
    if (braking.size() > static_cast<std::size_t>(kMaxMeasurements)) {
      return fail_core(Status::braking_table_too_large, "braking", braking.size(), kMaxMeasurements);
    }
    for (std::size_t i = 0; i < braking.size(); ++i) {
      const std::string at = "braking[" + std::to_string(i) + "]";
      BrakingMeasurement m;
      if (!tuple(braking[i], at, 2, "[v, s]") || !number(braking[i][0], at + ".v", &m.v) ||
          !number(braking[i][1], at + ".s", &m.s)) {
        return false;
      }
      out->braking.push_back(m);
    }
    if (!number(root["latency"], "latency", &out->latency)) {
      return false;
    }
    if (root.contains("arc_segments") && !int32(root["arc_segments"], "arc_segments", &out->arc_segments)) {
      return false;
    }
    if (!root.contains("scanner")) {
      return true;
    }
    const json& sc = root["scanner"];
    ScannerConfig& c = out->scanner;
    out->has_scanner = true;
    return object(sc, "scanner", {"pose", "fov", "sectors", "unit"}, {}) &&
           tuple(sc["pose"], "scanner.pose", 3, "[x, y, theta]") &&
           number(sc["pose"][0], "scanner.pose[0]", &c.x) && number(sc["pose"][1], "scanner.pose[1]", &c.y) &&
           number(sc["pose"][2], "scanner.pose[2]", &c.theta) &&
           tuple(sc["fov"], "scanner.fov", 2, "[min, max]") &&
           number(sc["fov"][0], "scanner.fov[0]", &c.fov_min) &&
           number(sc["fov"][1], "scanner.fov[1]", &c.fov_max) &&
           int32(sc["sectors"], "scanner.sectors", &c.sectors) && number(sc["unit"], "scanner.unit", &c.unit);
  }

 private:
  std::string origin_;
};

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

Failure core_failure(const Diagnostic& diagnostic) {
  char sentence[320];
  (void)describe(diagnostic, sentence, sizeof sentence);
  return Failure{status_name(diagnostic.status), sentence};
}

VehicleConfig VehicleFile::view() const {
  VehicleConfig c;
  c.shape = shape;
  c.braking = braking;
  c.latency = latency;
  c.arc_segments = arc_segments;
  c.has_scanner = has_scanner;
  c.scanner = scanner;
  return c;
}

std::optional<Failure> load_vehicle_file(const std::string& path, VehicleFile* out) {
  const auto unreadable = [&path](const char* why) {
    return Failure{status::kFileUnreadable,
                   with_prefix(status::kFileUnreadable, json_quoted(path), std::string("cannot read the file: ") + why)};
  };
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) {
    return unreadable(std::strerror(errno));
  }
  std::string text;
  char chunk[65536];
  std::size_t got = 0;
  while ((got = std::fread(chunk, 1, sizeof chunk, file.get())) > 0) {
    text.append(chunk, got);
    if (text.size() > kMaxFileBytes) {
      return Failure{status::kFileTooLarge, with_prefix(status::kFileTooLarge, json_quoted(path),
                                                         "the file is larger than " +
                                                             std::to_string(kMaxFileBytes) + " bytes")};
    }
  }
  if (std::ferror(file.get()) != 0) {
    return unreadable(std::strerror(errno));  // e.g. a directory: EISDIR
  }
  return parse_vehicle_json(text, path, out);
}

std::optional<Failure> parse_vehicle_json(std::string_view text, const std::string& origin, VehicleFile* out) {
  DomBuilder builder(origin);
  const bool parsed = json::sax_parse(text, &builder);
  if (builder.failure) {
    return builder.failure;
  }
  if (!parsed) {  // every SAX refusal records a failure; this is a safety net
    return Failure{status::kJsonSyntax, with_prefix(status::kJsonSyntax, origin, "the file is not valid JSON")};
  }
  Reader reader(origin);
  VehicleFile file;
  if (!reader.vehicle(builder.root, &file)) {
    return reader.failure;
  }
  *out = std::move(file);
  return std::nullopt;
}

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

std::optional<Failure> load_case(const std::string& config_path, std::string_view v, std::string_view w,
                                 VehicleFile* file, VelocityBox* velocity) {
  if (auto f = parse_interval(v, "--v", &velocity->v_min, &velocity->v_max)) {
    return f;
  }
  if (auto f = parse_interval(w, "--w", &velocity->w_min, &velocity->w_max)) {
    return f;
  }
  return load_vehicle_file(config_path, file);
}

}  // namespace sams::cli
