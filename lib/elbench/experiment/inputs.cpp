#include "elbench/experiment/inputs.hpp"

#include "elbench/model/description_bytes.hpp"
#include "elbench/io/json_summary.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/experiment/build.hpp"

namespace elbench::experiment {
namespace {

/// A field of the identity: its name and its bytes, each with its length,
/// so no two different lists of fields write the same text.
void field(std::string& out, const std::string& name, const std::string& bytes) {
  out += name + ' ' + std::to_string(bytes.size()) + ':' + bytes + '\n';
}

}  // namespace

std::string identity(const Inputs& in) {
  const scenario::Scenario s = scenario::parse_scenario(in.scenario_text, in.scenario_file, in.sets);
  std::string text;
  field(text, "scenario", scenario::effective_text(in.scenario_text, in.scenario_file, in.sets));
  // The run reads the plant's file when it loads the scenario: what it read then is hashed now.
  if (!s.plant_file.empty()) field(text, "plant file", io::sha256_hex(model::description_bytes(s.plant_file)));
  for (const std::string& part : in.registered) field(text, "registered", part);
  field(text, "elbench", build_stamp());
  return io::sha256_hex(text);
}

std::string identity_of(const std::string& identity, const std::string& what, const std::string& name) {
  std::string text;
  field(text, "study", identity);
  field(text, what, name);
  return io::sha256_hex(text);
}

}  // namespace elbench::experiment
