#include "run/stage_keys.hpp"

#include <cstdio>
#include <sstream>


namespace gp {
namespace {

std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

StageKey finish(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return {text, buf};
}

}  // namespace

StageKey packing_key(const PackingSpec& s) {
  std::ostringstream t;
  // The major version: a change of kernels that alters results bumps it (docs/ARCHITECTURE.md);
  // 2: FIRE mixes with |v| before the kick; 3: the Newton finish.
  t << "packing/3 cells=" << s.cells << " phi=" << hex(s.phi) << " k=" << hex(s.k) << " remove=" << s.remove
    << " seed=" << s.seed << " f_tol=" << hex(s.fire.f_tol) << " max_steps=" << s.fire.max_steps
    << " dt=" << hex(s.fire.dt_start) << "," << hex(s.fire.dt_max) << "," << hex(s.fire.dt_min)
    << " skin=" << hex(s.fire.skin) << " newton_below=" << hex(s.fire.newton.start_below) << " law=" << s.law;
  return finish(t.str());
}

StageKey response_key(const StageKey& packing, const ResponseSpec& s) {
  std::ostringstream t;
  t << "response/3 [" << packing.text << "] source=" << to_string(s.source);
  if (s.source == SourceKind::inflation) {
    t << " delta_d=";
    for (double d : s.delta_d) t << hex(d) << ",";
  } else {
    t << " force=";
    for (double f : s.force) t << hex(f) << ",";
    t << " axis=" << s.axis;
  }
  t << " methods=";
  for (ResponseMethod m : s.methods) t << to_string(m) << ",";
  t << " radius=" << hex(s.radius) << " depths=";
  for (double h : s.depths) t << hex(h) << ",";
  t << " pixel=" << hex(s.pixel) << " strip=" << hex(s.strip) << " slab=" << hex(s.slab)
    << " gaussian=" << hex(s.gaussian_width) << " radial_bin=" << hex(s.radial_bin)
    << " cg=" << hex(s.cg.rel_tol) << "," << s.cg.precondition << "," << s.cg.max_iterations
    << " f_tol=" << hex(s.fire.f_tol) << " max_steps=" << s.fire.max_steps << " skin=" << hex(s.fire.skin)
    << " newton_below=" << hex(s.fire.newton.start_below);
  return finish(t.str());
}

}  // namespace gp
