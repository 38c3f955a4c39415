#include "run/stage_keys.hpp"

#include <cstdio>

#include "io/fnv1a_hash.hpp"
#include "workflow/packing_protocol.hpp"
#include "workflow/parameters.hpp"

namespace gp {
namespace {

// "tag name=value name=value ...": every parameter of the stage in the parameter table's
// order, so that a parameter keys its stage by being declared for it; a packing's only those
// its protocol reads (an FCC packing is not keyed by packing.particles, which it ignores), and
// a parameter with a keys_when rule only where the rule holds (ParameterSpec::keys_when).
std::string key_text(const std::string& tag, Stage stage, const Workflow& w) {
  std::string text = tag;
  for (const ParameterSpec& p : parameters()) {
    if (p.stage != stage) continue;
    if (stage == Stage::packing && !key_applies_to_protocol(w.packing, p.name)) continue;
    if (p.keys_when && !p.keys_when(w)) continue;
    text += ' ';
    text += p.attribute;
    text += '=';
    text += canonical_text(p.get(w));
  }
  return text;
}

StageKey finish(const std::string& text) {
  io::Fnv1aHash h;
  h.add(text);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h.value()));
  return {text, buf};
}

}  // namespace

StageKey packing_key(const PackingSpec& s) {
  Workflow w;
  w.packing = s;
  // The major version: a change of kernels that alters results bumps it (docs/ARCHITECTURE.md);
  // 2: FIRE mixes with |v| before the kick; 3: the Newton finish.
  return finish(key_text("packing/3", Stage::packing, w));
}

StageKey response_key(const StageKey& packing, const ResponseSpec& s) {
  Workflow w;
  w.response = s;
  // 4: true-position profiles, background, sum rule and linear-regime gate in the file.
  std::string tag = "response/4 [";
  tag += packing.text;
  tag += ']';
  return finish(key_text(tag, Stage::response, w));
}

}  // namespace gp
