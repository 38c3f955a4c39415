#pragma once
// The source seam: what perturbs the relaxed packing. Every source is described by what it
// does per unit of its amplitude a (delta_d for an inflation, the force F for the force
// sources), so that one linear solve and one re-relaxation serve them all:
//
//   diameter_rate  d(d_i)/da, N: the inflation's growth (zero for the force sources)
//   load           f_ext_i / a, 3N: constant external forces (empty for the inflation)
//
// The first-order force change at fixed positions is g = source_force(diameter_rate) + load
// (linear_response.hpp), and the re-relaxation grows the diameters by a diameter_rate and adds
// a load to the contact forces (perturbation.hpp). Kinds (docs/response.md, "Sources"):
//   inflation  the central particle, or every particle within `radius` of it, grows by delta_d
//              (docs/protocol.md "Perturb").
//   point      a force F along the axis e on the central particle s, balanced by -F e/(N_nr - 1)
//              on every other non-rattler, so that the periodic box stays in equilibrium: the
//              Green's function proper.
//   dipole     forces -F n on s and +F n on its partner p, n the unit vector from s to p: the
//              pair pushed apart along its line of centres; p is the contact partner of s (not a
//              rattler) whose line of centres lies closest to the axis (largest |n . e|, ties:
//              lowest index).
// The central particle is the non-rattler nearest the box centre (ties: lowest index).
// Units: lengths d, forces k d; the load is dimensionless (force per unit force).
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "kernels/response/response_state.hpp"
#include "kernels/stress/stress_maps.hpp"

namespace gp {

enum class SourceKind { inflation, point, dipole };
// "inflation", "point", "dipole"; parse throws std::invalid_argument naming the three.
std::string to_string(SourceKind kind);
SourceKind parse_source_kind(const std::string& name);
// Axes by index 0, 1, 2: "x", "y", "z".
std::string axis_name(int axis);
int parse_axis(const std::string& name);

struct SourceSpec {
  SourceKind kind = SourceKind::inflation;
  double radius = 0;  // inflation: 0 for the central particle alone, else the region's radius, d
  int axis = 2;       // point, dipole: the direction e (0 x, 1 y, 2 z)
};

struct Source {
  SourceKind kind = SourceKind::inflation;
  int axis = 2;
  std::size_t centre = 0;              // the central particle s
  std::vector<std::size_t> particles;  // inflated ones (ascending); {s} for a point force; {s, p} for a dipole
  Vec3 origin;                         // where maps are centred: s, or the dipole's midpoint
  std::vector<double> diameter_rate;   // N
  std::vector<double> load;            // 3N, or empty
  bool has_load() const { return !load.empty(); }
};

// The source a spec describes at the relaxed state (its network's rattlers are passed over).
// Throws std::invalid_argument for a radius outside [0, L/2), a dipole source without
// non-rattler contacts, or a packing of rattlers only.
Source make_source(const Packing& p, const ResponseState& state, const ContactLaw& law, const SourceSpec& spec);
// An inflation of `particles` (ascending, `centre` among them), for callers that choose them.
Source inflation_source(const Packing& p, std::size_t centre, const std::vector<std::size_t>& particles);

// The faces whose maps are equivalent for this source, with the sign each enters the pooled
// map with: all six (+1) for an inflation; for the force sources the two faces of the axis,
// the -e face with sign -1 for a point force (its stress field is odd under inversion through
// the source) and +1 for a dipole (even).
std::vector<SignedFace> map_faces(SourceKind kind, int axis);

// The force scale F per unit amplitude, which normalises the rescaled profiles: for an
// inflation the first-order force change of a contact of the centre, k_n / 2, with k_n the
// law's stiffness at the mean overlap of the centre's contacts (Hookean: k/2, so F = k delta_d / 2
// as in docs/protocol.md); 1 for the force sources (F is their amplitude). Throws
// std::invalid_argument if an inflated centre has no contact.
double force_scale(const Packing& p, const ResponseState& state, const ContactLaw& law, const Source& source);

// The particle nearest the box centre (minimum image; ties: lowest index), skipping those
// flagged in `excluded` (if given): the response passes the rattlers, since a particle without
// load-bearing contacts transmits nothing at first order (docs/response.md).
std::size_t central_particle(const Packing& p, const std::vector<bool>& excluded = {});
// The central particle and, for radius > 0, every other non-excluded particle whose centre
// lies within `radius` of it (minimum image). Ascending indices.
std::vector<std::size_t> source_particles(const Packing& p, double radius, const std::vector<bool>& excluded = {});

// g of a diameter change at fixed positions (3N): for every contact, the contact distance
// grows by (rate_i + rate_j)/2 per unit amplitude, so the force on j grows by
// k_n (rate_i + rate_j)/2 n_ij, k_n the law's stiffness at the contact's overlap (Hookean: k).
// Only contacts between active particles count.
std::vector<double> source_force(const Packing& p, const NeighbourList& nlist, const ContactLaw& law,
                                 std::span<const double> rate, const std::vector<bool>& active);

}  // namespace gp
