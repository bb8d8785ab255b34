// SPDX-License-Identifier: MIT
// REQ-FILE: IN-1 OVF-1
// Target `config_json`: bytes -> the CLI's vehicle-file reader (cli/config_json.hpp,
// parse_vehicle_json) -> the core's validation (sams::prepare_vehicle, FP traps on).
// Never a crash, always a status: a crash, an escaping exception, UB or a trapped FP exception is
// a finding; so is a rejection without a status or a sentence, a status name that neither the CLI nor the
// core defines, a core rejection whose sentence (cli::core_failure) does not carry the core's status
// name, and an IN-1 disagreement with judge/domain.hpp (a parsed configuration outside SPEC §3
// accepted, or one inside rejected; borderline ones are not judged).
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

#include "config_json.hpp"
#include "fuzz/fuzz_input.hpp"
#include "judge/core_run.hpp"
#include "judge/domain.hpp"
#include "sams/vehicle.hpp"

namespace {

bool known_cli_status(const std::string& s) {
  namespace st = sams::cli::status;
  for (const char* name : {st::kFileUnreadable, st::kFileTooLarge, st::kJsonSyntax, st::kFieldMissing, st::kFieldUnknown,
                           st::kFieldDuplicate, st::kFieldWrongType, st::kFieldWrongLength, st::kValueNotFloat32,
                           st::kValueNotInteger, st::kValueNotInt32, st::kBrakeKindUnknown, st::kBrakingModelUnknown,
                           st::kPhysicsMomentsUndefined}) {
    if (s == name) return true;
  }
  for (int i = 0; i < sams::kStatusCount; ++i) {  // the reader refuses oversized arrays with core statuses
    if (i != 0 && s == sams::status_name(static_cast<sams::Status>(i))) return true;
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sams;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  cli::VehicleFile file;
  const std::optional<cli::Failure> failure = cli::parse_vehicle_json(text, "fuzz.json", &file);
  if (failure) {
    if (failure->status.empty() || failure->message.empty()) {
      fuzz::report_finding("IN-1", "a rejected file without a status or a sentence");
    }
    if (!known_cli_status(failure->status)) {
      std::fprintf(stderr, "status \"%s\"\n", failure->status.c_str());
      fuzz::report_finding("IN-1", "a rejection with a status the CLI does not define");
    }
    return 0;
  }
  const VehicleConfig config = file.view();
  static const auto vehicle = std::make_unique<Vehicle>();
  Diagnostic diagnostic;
  Status st;
  {
    judge::FpTrap trap;
    st = prepare_vehicle(config, vehicle.get(), &diagnostic);
  }
  // judge/domain.hpp restates SPEC §3 with the physics rules (physics_in_domain); a rejection by
  // the physics alone (the configuration without it is accepted) must name a physics field.
  Status domain_status = st;
  if (config.has_physics) {
    VehicleConfig without = config;
    without.has_physics = false;
    judge::FpTrap trap;
    domain_status = validate_vehicle(without);
  }
  const judge::Domain domain = judge::config_in_domain(config);
  if (st == Status::safe && domain == judge::Domain::outside) {
    fuzz::report_finding("IN-1", "a configuration outside SPEC §3 was accepted");
  }
  if (st != Status::safe && domain == judge::Domain::inside) {
    std::fprintf(stderr, "prepare_vehicle: %s\n", status_name(st));
    fuzz::report_finding("IN-1", "a configuration inside SPEC §3 was rejected");
  }
  if (st == Status::safe) {
    return 0;
  }
  if (domain_status == Status::safe && (diagnostic.field == nullptr || std::strncmp(diagnostic.field, "physics", 7) != 0)) {
    std::fprintf(stderr, "prepare_vehicle: %s, field %s\n", status_name(st), diagnostic.field ? diagnostic.field : "-");
    fuzz::report_finding("IN-1", "a rejection by the physics alone that names no physics field");
  }
  const cli::Failure f = cli::core_failure(diagnostic);
  if (f.status != status_name(st) || f.message.empty()) {
    std::fprintf(stderr, "core %s, CLI status \"%s\", sentence \"%s\"\n", status_name(st), f.status.c_str(), f.message.c_str());
    fuzz::report_finding("IN-1", "a core rejection without its status name or a sentence");
  }
  return 0;
}
