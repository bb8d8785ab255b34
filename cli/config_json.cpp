// SPDX-License-Identifier: MIT
#include "config_json.hpp"
#include "config_schema.hpp"
#include "physics_defaults.hpp"
#include "json_numbers.hpp"
#include "json_text.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <span>

#include <nlohmann/json.hpp>

namespace sams::cli {
namespace {

using json = nlohmann::json;

std::string with_prefix(const char* status, const std::string& origin, const std::string& text) {
  return std::string(status) + ": " + origin + ": " + text + ".";
}

using schema::Field;
using schema::Kind;
using schema::Node;
using schema::fields_of;
using schema::kind_of;
using schema::tuple_of;
using schema::Tuple;

/// Names the value that frames_[0, levels) lead to in a sentence: "shape[3].x", "scanner.pose[2]".
struct PathOf {
  std::size_t levels;
};

/// Fills a vehicle file straight from nlohmann's SAX events, without a DOM: reading allocates
/// nothing but the sentence of a failure (the vectors are filled once, at the end), and the
/// parse stops at the first problem. So the problem reported is the first one met in byte order:
/// an unknown or duplicate field at its key, a missing one at its object's closing brace, a wrong
/// type where the value starts (a container in a scalar's place at its end, once its elements are
/// counted for the sentence), an element beyond the core's capacity (the 65th shape point) where
/// it starts, a syntax error where the parser meets it.
class VehicleReader {
 public:
  using string_t = json::string_t;

  explicit VehicleReader(const std::string& origin) : origin_(origin) {}

  std::optional<Failure> failure;

  bool null() { return scalar(json(nullptr)); }
  bool boolean(bool v) { return scalar(json(v)); }
  bool number_integer(json::number_integer_t v) { return scalar(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return scalar(json(v)); }
  bool number_float(json::number_float_t v, const string_t&) { return scalar(json(v)); }
  bool binary(json::binary_t&) { return false; }  // JSON text has no binary values
  bool start_object(std::size_t) { return open(Kind::object); }
  bool start_array(std::size_t) { return open(Kind::array); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool string(string_t& v) {
    if (skip_depth_ > 0) {
      return skipped_element(true);
    }
    if (!begin()) {
      return false;
    }
    switch (kind_of(node_)) {  // no json value is built for a string
      case Kind::any: return true;
      case Kind::string: return node_ == Node::brake_kind ? read_brake_kind(v) : read_braking_model(v);
      default: return wrong_type(node_, what_string(v));
    }
  }

  bool key(string_t& k) {
    if (skip_depth_ > 0) {
      return skipped_element(false);
    }
    Frame& top = frames_[depth_ - 1];  // an object of the schema: vehicle, scanner, physics, a brake
    const std::span<const Field> fields = fields_of(top.node);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (fields[i].name != k) {
        continue;
      }
      if ((top.seen & (1u << i)) != 0) {
        return fail(status::kFieldDuplicate, "field \"", fields[i].name, "\" appears twice in ",
                    PathOf{depth_ - 1}, " (the second would silently replace the first)");
      }
      top.seen |= 1u << i;
      top.field = static_cast<std::uint8_t>(i);
      return true;
    }
    const std::string_view nearest = schema::nearest_name(k, fields, [](const Field& f) { return f.name; });
    return fail(status::kFieldUnknown, "field ", json_quoted(k), " in ", PathOf{depth_ - 1}, " is not known",
                nearest.empty() ? "" : " (did you mean \"", nearest, nearest.empty() ? "" : "\"?)");
  }

  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& ex) {
    if (ex.id == 406) {  // a number beyond double: certainly beyond float32
      constexpr std::string_view range = " is beyond the float32 range of +/-3.40282347e+38";
      if (skip_depth_ > 0) {  // somewhere inside a skipped container
        return fail(status::kValueNotFloat32, token, " (byte ", position, ") in ", PathOf{depth_}, range);
      }
      return begin() &&
             fail(status::kValueNotFloat32, PathOf{depth_}, " = ", token, " (byte ", position, ")", range);
    }
    std::string_view what = ex.what();
    if (const auto end = what.find("] "); end != std::string_view::npos) {
      what.remove_prefix(end + 2);  // drop "[json.exception.parse_error.101] "
    }
    return fail(status::kJsonSyntax, what, " (byte ", position, ")");
  }

  /// Element `count` - 1 (count >= 1) of an array being read, appended when it is new.
  template <class T>
  static T& element(std::vector<T>& array, std::size_t count) {
    if (array.size() < count) array.resize(count);
    return array[count - 1];
  }

  /// After a parse that succeeded: the root object was complete and valid.
  void result(VehicleFile* out) const { *out = file_; }

  /// After result(): which of the physics moments the file gave (the others are defaults).
  bool has_inertia = false;
  bool has_centroid = false;

 private:
  struct Frame {
    Node node;
    std::uint8_t field = 0;  // objects: the member being read (index in fields_of)
    std::uint8_t seen = 0;   // objects: one bit per member met
    std::size_t count = 0;   // arrays: elements begun
  };

  /// The sentence is built in one string: on a fuzzer's inputs the error paths are the common ones.
  template <class... Parts>
  bool fail(const char* st, const Parts&... parts) {
    std::string sentence;
    sentence.reserve(160);
    sentence.append(st).append(": ").append(origin_).append(": ");
    (append(&sentence, parts), ...);
    sentence += '.';
    failure = Failure{st, std::move(sentence)};
    return false;
  }

  void append(std::string* s, std::string_view part) const { s->append(part); }

  void append(std::string* s, std::size_t n) const {
    char digits[24];
    s->append(digits, std::to_chars(digits, digits + sizeof digits, n).ptr);
  }

  void append(std::string* s, PathOf path) const {
    const std::size_t start = s->size();
    for (std::size_t i = 0; i < path.levels; ++i) {
      const Frame& f = frames_[i];
      if (kind_of(f.node) == Kind::object) {
        s->append(s->size() == start ? "" : ".").append(fields_of(f.node)[f.field].name);
        continue;
      }
      const std::size_t k = f.count - 1;
      if (const Tuple t = tuple_of(f.node); t.members != nullptr && k < t.size) {  // shape, braking: none
        s->append(1, '.').append(1, t.members[k]);
      } else {
        s->append(1, '[');
        append(s, k);
        s->append(1, ']');
      }
    }
    if (s->size() == start) {
      s->append("the vehicle configuration");
    }
  }

  bool fail_core(Status st, const char* field, std::int32_t limit) {
    // Reading stops at the element beyond the limit: the sentence names it, not the array's size.
    failure = core_failure(Diagnostic{st, field, limit, nullptr, limit + 1.0, static_cast<double>(limit)});
    return false;
  }

  /// physics.brakes[i].kind: one of schema::kBrakeKinds. Viscous is read: the core refuses it (A3b).
  bool read_brake_kind(std::string_view word) {
    const auto& kinds = schema::kBrakeKinds;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      if (kinds[i] == word) {
        element(file_.brakes, frames_[depth_ - 2].count).kind = static_cast<BrakeKind>(i);
        return true;
      }
    }
    const std::string_view nearest = schema::nearest_name(word, kinds, [](std::string_view w) { return w; });
    return fail(status::kBrakeKindUnknown, PathOf{depth_}, " = ", json_quoted(word),
                " is not a brake kind (\"coulomb\", \"proportional\", \"power\" or \"viscous\")",
                nearest.empty() ? "" : " (did you mean \"", nearest, nearest.empty() ? "" : "\"?)");
  }

  /// braking_model: "paper" (the paper's BM although physics is given) or "physics" (BM*).
  bool read_braking_model(std::string_view word) {
    if (word == schema::kBrakingModels[0] || word == schema::kBrakingModels[1]) {
      file_.paper_braking_model = word == schema::kBrakingModels[0];
      asks_for_physics_ = !file_.paper_braking_model;
      return true;
    }
    const std::string_view nearest =
        schema::nearest_name(word, schema::kBrakingModels, [](std::string_view w) { return w; });
    return fail(status::kBrakingModelUnknown, PathOf{depth_}, " = ", json_quoted(word),
                " is not a braking model (\"paper\" or \"physics\")",
                nearest.empty() ? "" : " (did you mean \"", nearest, nearest.empty() ? "" : "\"?)");
  }

  bool wrong_type(Node node, const std::string& what) {
    switch (kind_of(node)) {
      case Kind::object:
        return fail(status::kFieldWrongType, PathOf{depth_}, " must be an object, but it is ", what);
      case Kind::array:
        return fail(status::kFieldWrongType, PathOf{depth_}, " must be an array, but it is ", what);
      case Kind::string:
        return fail(status::kFieldWrongType, PathOf{depth_}, " must be a string, but it is ", what);
      case Kind::float32: {
        const ReadError e = float32_wrong_type(what, false);
        return fail(e.status, PathOf{depth_}, e.text);
      }
      default: {
        const ReadError e = int32_wrong_type(what);
        return fail(e.status, PathOf{depth_}, e.text);
      }
    }
  }

  /// A value starts: counts it in its array and sets node_ to what it must be. False for an element
  /// beyond the core's capacity, so that the work on an oversized array stays bounded.
  bool begin() {
    if (depth_ == 0) {
      node_ = Node::vehicle;
      return true;
    }
    Frame& top = frames_[depth_ - 1];
    switch (top.node) {
      case Node::vehicle:
      case Node::scanner:
      case Node::physics:
      case Node::brake: node_ = fields_of(top.node)[top.field].node; return true;
      case Node::shape:
        if (top.count == static_cast<std::size_t>(kMaxShapePoints)) {
          return fail_core(Status::shape_too_large, "shape", kMaxShapePoints);
        }
        node_ = Node::point;
        break;
      case Node::braking:
        if (top.count == static_cast<std::size_t>(kMaxMeasurements)) {
          return fail_core(Status::braking_table_too_large, "braking", kMaxMeasurements);
        }
        node_ = Node::measurement;
        break;
      case Node::brakes:
        if (top.count == static_cast<std::size_t>(kMaxBrakes)) {
          return fail_core(Status::physics_brakes_too_many, "physics.brakes", kMaxBrakes);
        }
        node_ = Node::brake;
        break;
      default: node_ = top.count < tuple_of(top.node).size ? Node::coordinate : Node::extra; break;
    }
    ++top.count;
    return true;
  }

  /// Where a number of node_ goes (a scalar field, or a coordinate of the open tuple).
  float* float_slot() {
    switch (node_) {
      case Node::latency: return &file_.latency;
      case Node::unit: return &file_.scanner.unit;
      case Node::mass: return &file_.mass;
      case Node::inertia: return &file_.inertia;
      case Node::coefficient: return &element(file_.brakes, frames_[depth_ - 2].count).c;
      default: break;
    }
    const Frame& top = frames_[depth_ - 1];
    const std::size_t k = top.count - 1;
    switch (top.node) {
      case Node::point: {
        Vec2& p = element(file_.shape, frames_[depth_ - 2].count);
        return k == 0 ? &p.x : &p.y;
      }
      case Node::measurement: {
        BrakingMeasurement& m = element(file_.braking, frames_[depth_ - 2].count);
        return k == 0 ? &m.v : &m.s;
      }
      case Node::at: {
        Vec2& p = element(file_.brakes, frames_[depth_ - 3].count).at;
        return k == 0 ? &p.x : &p.y;
      }
      case Node::centroid: return k == 0 ? &file_.centroid.x : &file_.centroid.y;
      case Node::pose: return k == 0 ? &file_.scanner.x : k == 1 ? &file_.scanner.y : &file_.scanner.theta;
      default: return k == 0 ? &file_.scanner.fov_min : &file_.scanner.fov_max;
    }
  }

  bool scalar(const json& j) {
    if (skip_depth_ > 0) {
      return skipped_element(true);
    }
    if (!begin()) {
      return false;
    }
    std::optional<ReadError> e;
    switch (kind_of(node_)) {
      case Kind::any: return true;
      case Kind::float32: e = check_float32(j, float_slot(), false); break;
      case Kind::int32:
        e = check_int32(j, node_ == Node::sectors ? &file_.scanner.sectors : &file_.arc_segments);
        break;
      default: return wrong_type(node_, what_is(j));
    }
    return !e || fail(e->status, PathOf{depth_}, e->text);
  }

  bool open(Kind kind) {
    if (skip_depth_ > 0) {
      skipped_element(true);
      ++skip_depth_;
      return true;
    }
    if (!begin()) {
      return false;
    }
    if (kind_of(node_) == kind) {
      frames_[depth_++] = Frame{node_};  // the schema is five containers deep at most
      return true;
    }
    // A container in the wrong place (or an extra element) is read to its end with a counter, not a
    // stack: its nesting costs nothing here, and the sentence can say how many elements it has.
    skip_depth_ = 1;
    skip_count_ = 0;
    skip_array_ = kind == Kind::array;
    return true;
  }

  /// A value or key in a skipped container: counts the direct elements of an array, members of an object.
  bool skipped_element(bool value) {
    if (skip_depth_ == 1 && value == skip_array_) {
      ++skip_count_;
    }
    return true;
  }

  bool close() {
    if (skip_depth_ > 0) {
      if (--skip_depth_ > 0 || node_ == Node::extra) {
        return true;
      }
      return wrong_type(node_, what_container(skip_array_, skip_count_));
    }
    const Frame& top = frames_[depth_ - 1];
    switch (top.node) {
      case Node::vehicle:
      case Node::scanner:
      case Node::physics:
      case Node::brake: {
        const std::span<const Field> fields = fields_of(top.node);
        for (std::size_t i = 0; i < fields.size(); ++i) {
          if (fields[i].required && (top.seen & (1u << i)) == 0) {
            return fail(status::kFieldMissing, PathOf{depth_ - 1}, " has no field \"", fields[i].name,
                        "\", which is required");
          }
        }
        if (top.node == Node::vehicle && asks_for_physics_ && !file_.has_physics) {
          return fail(status::kFieldMissing, "braking_model = \"physics\" needs the field \"physics\", which ",
                      PathOf{depth_ - 1}, " does not have");
        }
        file_.has_scanner = file_.has_scanner || top.node == Node::scanner;
        if (top.node == Node::physics) {
          file_.has_physics = true;
          has_inertia = (top.seen & (1u << schema::kInertiaField)) != 0;
          has_centroid = (top.seen & (1u << schema::kCentroidField)) != 0;
        }
        break;
      }
      case Node::shape: file_.shape.resize(top.count); break;
      case Node::braking: file_.braking.resize(top.count); break;
      case Node::brakes: file_.brakes.resize(top.count); break;
      default: {
        const Tuple t = tuple_of(top.node);
        if (top.count != t.size) {
          return fail(status::kFieldWrongLength, PathOf{depth_ - 1}, " must have ", t.size, " elements ",
                      t.form, ", but it has ", top.count);
        }
      }
    }
    --depth_;
    return true;
  }

  const std::string& origin_;
  // Open containers of the schema: vehicle, then shape and a point, say; at most
  // vehicle, physics, brakes, a brake and its `at`.
  std::array<Frame, 5> frames_{};
  std::size_t depth_ = 0;
  Node node_ = Node::vehicle;      // the value begun last
  std::size_t skip_depth_ = 0;     // open containers of the value being skipped
  std::size_t skip_count_ = 0;
  bool skip_array_ = false;

  // What is read so far; an array element is appended when it begins (element() grows the
  // array to the frame's count, which the limit checks keep within the core's capacities).
  VehicleFile file_;
  bool asks_for_physics_ = false;  // braking_model = "physics"
};

}  // namespace

Failure core_failure(const Diagnostic& diagnostic) {
  char sentence[320];
  (void)describe(diagnostic, sentence, sizeof sentence);
  return Failure{status_name(diagnostic.status), sentence};
}

std::optional<std::string> read_text_file(const std::string& path, std::size_t limit, std::string* text) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) return std::string(std::strerror(errno));
  char chunk[65536];
  std::size_t got = 0;
  while ((got = std::fread(chunk, 1, sizeof chunk, file.get())) > 0) {
    text->append(chunk, got);
    if (text->size() > limit) return std::string(kFileTooLargeReason);
  }
  if (std::ferror(file.get()) != 0) return std::string(std::strerror(errno));
  return std::nullopt;
}

std::optional<Failure> load_vehicle_file(const std::string& path, VehicleFile* out) {
  const auto unreadable = [&path](const char* why) {
    return Failure{status::kFileUnreadable,
                   with_prefix(status::kFileUnreadable, json_quoted(path), std::string("cannot read the file: ") + why)};
  };
  std::string text;
  if (const std::optional<std::string> why = read_text_file(path, kMaxFileBytes, &text)) {
    if (*why != kFileTooLargeReason) return unreadable(why->c_str());  // e.g. a directory: EISDIR
    return Failure{status::kFileTooLarge, with_prefix(status::kFileTooLarge, json_quoted(path),
                                                       "the file is larger than " + std::to_string(kMaxFileBytes) + " bytes")};
  }
  return parse_vehicle_json(text, path, out);
}

std::optional<Failure> parse_vehicle_json(std::string_view text, const std::string& origin, VehicleFile* out) {
  VehicleReader reader(origin);
  const bool parsed = json::sax_parse(text, &reader);
  if (reader.failure) {
    return std::move(reader.failure);
  }
  if (!parsed) {  // every SAX refusal records a failure; this is a safety net
    return Failure{status::kJsonSyntax, with_prefix(status::kJsonSyntax, origin, "the file is not valid JSON")};
  }
  reader.result(out);
  return fill_physics_defaults(reader.has_inertia, reader.has_centroid, origin, out);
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
