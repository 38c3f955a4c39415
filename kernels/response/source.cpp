#include "kernels/response/source.hpp"

#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "kernels/core/parallel.hpp"
#include "kernels/interaction/contact_loop.hpp"

namespace gp {

std::string to_string(SourceKind kind) {
  switch (kind) {
    case SourceKind::inflation: return "inflation";
    case SourceKind::point: return "point";
    case SourceKind::dipole: return "dipole";
  }
  return "?";
}

SourceKind parse_source_kind(const std::string& name) {
  for (SourceKind k : {SourceKind::inflation, SourceKind::point, SourceKind::dipole})
    if (name == to_string(k)) return k;
  throw std::invalid_argument("source \"" + name + "\" must be one of \"inflation\", \"point\", \"dipole\"");
}

std::string axis_name(int axis) { return std::string(1, static_cast<char>('x' + axis)); }

int parse_axis(const std::string& name) {
  if (name == "x" || name == "y" || name == "z") return name[0] - 'x';
  throw std::invalid_argument("axis \"" + name + "\" must be one of \"x\", \"y\", \"z\"");
}

std::size_t central_particle(const Packing& p, const std::vector<bool>& excluded) {
  if (p.size() == 0) throw std::invalid_argument("central_particle: empty packing");
  const Vec3 centre{p.box.L / 2, p.box.L / 2, p.box.L / 2};
  std::size_t best = 0;
  double best_d2 = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!excluded.empty() && excluded[i]) continue;
    const Vec3 d = p.box.separation(centre, p.position(i));
    const double d2 = dot(d, d);
    if (d2 < best_d2) {  // strict: the lowest index wins a tie
      best = i;
      best_d2 = d2;
    }
  }
  if (best_d2 == INFINITY) throw std::invalid_argument("central_particle: every particle is excluded (all rattlers)");
  return best;
}

std::vector<std::size_t> source_particles(const Packing& p, double radius, const std::vector<bool>& excluded) {
  if (!(radius >= 0)) throw std::invalid_argument("source radius must be >= 0");
  if (radius >= p.box.L / 2) throw std::invalid_argument("source radius must be below L/2");
  const std::size_t c = central_particle(p, excluded);
  if (radius == 0) return {c};
  std::vector<std::size_t> out;
  const Vec3 rc = p.position(c);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (i == c || ((excluded.empty() || !excluded[i]) && norm(p.box.separation(rc, p.position(i))) < radius))
      out.push_back(i);
  return out;
}

Source inflation_source(const Packing& p, std::size_t centre, const std::vector<std::size_t>& particles) {
  Source s;
  s.kind = SourceKind::inflation;
  s.centre = centre;
  s.particles = particles;
  s.origin = p.position(centre);
  s.diameter_rate.assign(p.size(), 0.0);
  for (std::size_t i : particles) s.diameter_rate.at(i) = 1.0;
  return s;
}

namespace {

// +e on the centre, -e / (N_nr - 1) on every other non-rattler.
Source point_force(const Packing& p, const ResponseState& state, std::size_t centre, int axis) {
  const std::vector<bool>& rattler = state.network.rattler;
  std::size_t others = 0;
  for (std::size_t i = 0; i < p.size(); ++i) others += !rattler[i] && i != centre;
  if (others == 0) throw std::invalid_argument("point source: no other non-rattler to balance the force");
  Source s;
  s.kind = SourceKind::point;
  s.axis = axis;
  s.centre = centre;
  s.particles = {centre};
  s.origin = p.position(centre);
  s.diameter_rate.assign(p.size(), 0.0);
  s.load.assign(3 * p.size(), 0.0);
  const double balance = -1.0 / static_cast<double>(others);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!rattler[i]) s.load[3 * i + static_cast<std::size_t>(axis)] = i == centre ? 1.0 : balance;
  return s;
}

// -n on the centre, +n on the partner whose line of centres lies closest to the axis.
template <ContactEvaluator Law>
Source force_dipole(const Packing& p, const ResponseState& state, std::size_t centre, int axis) {
  const std::vector<bool>& rattler = state.network.rattler;
  const auto a = static_cast<std::size_t>(axis);
  std::size_t partner = p.size();
  double best = -1;
  Vec3 n;
  for_each_contact<Law>(p, state.nlist, FastImage(p.box.L), centre, Partners::all,
                        [&](std::uint32_t j) { return bool(rattler[j]); }, [&](const Contact& c) {
                          const Vec3 u = (1.0 / c.distance()) * c.rij;
                          const double along = std::abs(u[a]);
                          if (along > best) {  // rows ascend, so the first of equals has the lowest index
                            best = along;
                            partner = c.j;
                            n = u;
                          }
                        });
  if (partner == p.size())
    throw std::invalid_argument("dipole source: particle " + std::to_string(centre) + " has no non-rattler contact");
  Source s;
  s.kind = SourceKind::dipole;
  s.axis = axis;
  s.centre = centre;
  s.particles = {centre, partner};
  s.origin = p.box.wrap(p.position(centre) + 0.5 * p.box.separation(p.position(centre), p.position(partner)));
  s.diameter_rate.assign(p.size(), 0.0);
  s.load.assign(3 * p.size(), 0.0);
  store3(s.load, centre, -n);
  store3(s.load, partner, n);
  return s;
}

}  // namespace

Source make_source(const Packing& p, const ResponseState& state, const ContactLaw& law, const SourceSpec& spec) {
  if (!(spec.axis >= 0 && spec.axis < 3)) throw std::invalid_argument("source axis must be 0, 1 or 2 (x, y, z)");
  const std::vector<bool>& rattler = state.network.rattler;
  const std::size_t centre = central_particle(p, rattler);
  switch (spec.kind) {
    case SourceKind::inflation:
      return inflation_source(p, centre, source_particles(p, spec.radius, rattler));
    case SourceKind::point:
      return point_force(p, state, centre, spec.axis);
    case SourceKind::dipole:
      return with_law(law, [&](const auto& l) {
        return force_dipole<std::decay_t<decltype(l)>>(p, state, centre, spec.axis);
      });
  }
  throw std::invalid_argument("unknown source kind");
}

std::vector<SignedFace> map_faces(SourceKind kind, int axis) {
  if (kind == SourceKind::inflation) return {std::begin(six_faces), std::end(six_faces)};
  const Face plus[3] = {Face::px, Face::py, Face::pz}, minus[3] = {Face::mx, Face::my, Face::mz};
  const auto a = static_cast<std::size_t>(axis);
  return {{plus[a], 1.0}, {minus[a], kind == SourceKind::point ? -1.0 : 1.0}};
}

double force_scale(const Packing& p, const ResponseState& state, const ContactLaw& law, const Source& source) {
  if (source.kind != SourceKind::inflation) return 1.0;
  return with_law(law, [&](const auto& l) {
    using Law = std::decay_t<decltype(l)>;
    double overlap = 0;
    std::size_t contacts = 0;
    for_each_contact<Law>(p, state.nlist, FastImage(p.box.L), source.centre, Partners::all, [&](const Contact& c) {
      overlap += c.overlap();
      ++contacts;
    });
    if (contacts == 0)
      throw std::invalid_argument("source particle " + std::to_string(source.centre) + " has no contact: no force scale");
    return 0.5 * l.stiffness(overlap / static_cast<double>(contacts));
  });
}

namespace {

template <ContactEvaluator Law>
std::vector<double> source_force_of(const Packing& p, const NeighbourList& nlist, const Law& law,
                                    std::span<const double> rate, const std::vector<bool>& active) {
  std::vector<double> g(3 * p.size(), 0.0);
  const FastImage image(p.box.L);
  for_each_particle(p.size(), [&](std::size_t i) {
    if (!active[i]) return;
    Vec3 gi;
    auto unchanged = [&](std::uint32_t j) { return Law::contact_distance(rate[i], rate[j]) == 0 || !active[j]; };
    for_each_contact<Law>(p, nlist, image, i, Partners::all, unchanged, [&](const Contact& c) {
      const double growth = Law::contact_distance(rate[i], rate[c.j]);
      gi -= (law.stiffness(c.overlap()) * growth / c.distance()) * c.rij;  // pushes i away from j
    });
    store3(g, i, gi);
  });
  return g;
}

}  // namespace

std::vector<double> source_force(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                                 std::span<const double> rate, const std::vector<bool>& active) {
  return with_law(law, [&](const auto& l) { return source_force_of(p, nlist, l, rate, active); });
}

}  // namespace gp
