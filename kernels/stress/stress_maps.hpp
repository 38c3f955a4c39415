#pragma once
// Face maps and side views of a per-particle stress field about a source (docs/protocol.md
// "Stress"; exact conventions in docs/maps.md).
//
// Units: lengths in d, stress in k/d, weights in d^3 (particle volumes). Every map is a
// volume-weighted mean of one normal stress component sigma^{ee}, e the depth direction.
//
// Frames: face e = s * axis n (s = +1 or -1). A particle at minimum-image separation r from
// the source has depth s r_n and in-plane coordinates (u, v) = s (r_{n+1}, r_{n+2}), indices
// mod 3: +z (x, y), +x (y, z), +y (z, x), and the negatives on the minus faces. The minus
// frame is the plus frame inverted through the source, so the six maps coincide for any
// field and packing that are invariant under inversion and the 3-fold rotation about (111)
// (in particular a perfect FCC crystal with the source on a site).
//
// Pixels: centres at integer multiples of the pixel size, so u = 0 is a pixel centre and the
// grid is symmetric under u -> -u. A pixel collects the periodic images of the particles, so
// the outermost columns, which reach just beyond +-L/2, see the same particles from both
// sides. Plain binning puts a particle in the pixel whose cell [c - p/2, c + p/2) holds it;
// the Gaussian option spreads its weight over nearby pixels. Empty pixels are NaN.
//
// Several fields on the same particles (the runs of one response share their packing's
// positions) are mapped in one call (StressFields): the slab selection and the kernel weight of
// each (particle, pixel) are computed once and every field's sums are added in the order a
// single-field call adds them, so each field's map has exactly the bits of the single-field
// function on a sample holding that field.
//
// The code is serial with a fixed particle order, hence deterministic.
#include <cstddef>
#include <span>
#include <vector>

#include "kernels/core/box.hpp"
#include "kernels/interaction/forces.hpp"
#include "kernels/core/vec3.hpp"

namespace gp {

// The per-particle field a map is made from.
struct StressSample {
  PeriodicBox box;
  std::vector<double> positions;  // 3N, any periodic image (separations are minimum-imaged)
  std::vector<double> weights;    // N, >= 0: particle volumes pi d_i^3 / 6 (volume_weights)
  std::vector<SymTensor> stress;  // N, per-particle stress (change), k/d
  Vec3 source;                    // source position x_s
};

// Several per-particle fields on one sample's particles, each N tensors (k/d). The multi-field
// functions take the box, positions, weights and source from a sample and ignore its own
// stress (which may be empty); they return one result per field, in this order.
using StressFields = std::span<const std::span<const SymTensor>>;

// pi d_i^3 / 6 for each diameter: the volume weighting of docs/protocol.md.
std::vector<double> volume_weights(const std::vector<double>& diameters);

enum class Face { px, mx, py, my, pz, mz };  // +x, -x, +y, -y, +z, -z
// The face's depth axis n: 0 x, 1 y, 2 z.
constexpr std::size_t face_axis(Face f) { return static_cast<std::size_t>(f) / 2; }
inline constexpr Face all_faces[6] = {Face::px, Face::mx, Face::py, Face::my, Face::pz, Face::mz};

// A face and the sign its values enter a pooled map with: -1 folds the face onto the others
// for a field that is odd under inversion through the source (a point force's), +1 otherwise.
struct SignedFace {
  Face face;
  double sign = 1.0;
};
inline constexpr SignedFace six_faces[6] = {{Face::px}, {Face::mx}, {Face::py}, {Face::my}, {Face::pz}, {Face::mz}};

struct MapGrid {
  double pixel = 0.5;           // pixel side p, 0 < p <= L/2
  double slab = 1.0;            // slab thickness, 0 < slab <= L; PROTOCOL default: a/2 for
                                // lattices (one (001) layer), 1 d otherwise; the caller chooses
  double gaussian_width = 0.0;  // w: 0 = plain binning; else a 2D Gaussian of standard
                                // deviation w, truncated at gaussian_reach * w <= L/2
};
inline constexpr double gaussian_reach = 5.0;  // truncation radius in widths: loses e^{-12.5}

// Row-major grid: value[j * nu + i] is column i (u), row j (v). Pixel centres are integer
// multiples of `pixel`: column i is centred at u = (first_u + i) * pixel, row j at
// v = (first_v + j) * pixel.
struct StressMap {
  std::size_t nu = 0, nv = 0;
  double pixel = 0;
  std::ptrdiff_t first_u = 0, first_v = 0;
  std::vector<double> value;   // weighted mean of sigma^{ee}, k/d; NaN where weight == 0
  std::vector<double> weight;  // summed (Gaussian-spread) particle weights, d^3

  double u_centre(std::size_t i) const { return centre(first_u, i); }
  double v_centre(std::size_t j) const { return centre(first_v, j); }
  // Outer edges of the grid, e.g. for drawing.
  double u_min() const { return (static_cast<double>(first_u) - 0.5) * pixel; }
  double u_max() const { return u_min() + static_cast<double>(nu) * pixel; }
  double v_min() const { return (static_cast<double>(first_v) - 0.5) * pixel; }
  double v_max() const { return v_min() + static_cast<double>(nv) * pixel; }

 private:
  // Integer index times pixel, so that index -k gives exactly minus index k.
  double centre(std::ptrdiff_t first, std::size_t i) const {
    return static_cast<double>(first + static_cast<std::ptrdiff_t>(i)) * pixel;
  }
};

// Face map at depth h in [0, L/2]: particles with periodic distance |s r_n - h| < slab/2 from
// the plane, binned in (u, v). The grid is square, centres from -K p to K p with
// K = floor(L / (2p) + 1/2), the smallest grid that covers [-L/2, L/2] with u = 0 a centre.
StressMap face_map(const StressSample& sample, Face face, double depth, const MapGrid& grid);

// The paper's map: the six face slabs binned into one grid, i.e. per pixel the pooled
// weighted mean sum_f W_f v_f / sum_f W_f (the plain mean of six whenever the six pixel
// weights agree, as on a lattice). NaN only where all six faces are empty.
StressMap six_face_mean(const StressSample& sample, double depth, const MapGrid& grid);
// The same pooling over the given faces, each face's values times its sign:
// sum_f W_f s_f v_f / sum_f W_f per pixel. six_face_mean is the pool of six_faces.
StressMap pooled_face_map(const StressSample& sample, std::span<const SignedFace> faces, double depth,
                          const MapGrid& grid);

// The same for several fields: result f is the single-field map of fields[f].
std::vector<StressMap> face_maps(const StressSample& geometry, StressFields fields, Face face, double depth,
                                 const MapGrid& grid);
std::vector<StressMap> pooled_face_maps(const StressSample& geometry, StressFields fields,
                                        std::span<const SignedFace> faces, double depth, const MapGrid& grid);

// The horizontal axis of a side view: the face's u or v.
enum class SideAxis { u, v };

// The particles a map draws from, one by one, at their true in-plane positions rather than
// binned: for per-particle renderings of the same slabs and for the true-position profiles
// (profiles.hpp), so that maps, pictures and profiles see exactly the same particles.
// `index` into the sample, (u, v) as above (d, minimum image), `offset` the periodic distance
// of the centre from the map's plane (face slab: s r_n - h; side slab: the coordinate across
// the slab), `weight` the sample's weight (d^3), `sigma` = sigma^{ee} (k/d).
struct SlabParticle {
  std::size_t index = 0;
  double u = 0, v = 0, offset = 0, weight = 0, sigma = 0;
};
// The particles face_map bins for the same face, depth and slab, in index order.
std::vector<SlabParticle> face_slab(const StressSample& sample, Face face, double depth, double slab);
// face_slab's selection for several fields (StressFields): the sample's own stress is not
// read (sigma is NaN), the caller takes each field's value by index.
std::vector<SlabParticle> face_slab_positions(const StressSample& geometry, Face face, double depth, double slab);
// Throws std::invalid_argument naming the problem unless the sample's box, positions, weights
// and source are valid and every field holds one finite tensor per particle.
void check_fields(const StressSample& geometry, StressFields fields);
// The particles side_view bins for the same face, axis and slab, in index order, with
// u = the horizontal coordinate and v = the depth s r_n.
std::vector<SlabParticle> side_slab(const StressSample& sample, Face face, SideAxis horizontal, double slab);

// Side view of one face: the slab |(other in-plane coordinate)| < slab/2 through the source,
// horizontal coordinate = the face's u (SideAxis::u) or v (SideAxis::v), rows = depth s r_n
// centred at 0, p, ..., K p (K as above; row 0 holds depths in [-p/2, p/2)). Value sigma^{ee}
// with e the face direction (the depth axis). first_v = 0.
StressMap side_view(const StressSample& sample, Face face, SideAxis horizontal, const MapGrid& grid);

// docs/protocol.md's side view: the 12 orientations (6 faces x 2 horizontal axes) pooled as in
// six_face_mean.
StressMap side_view(const StressSample& sample, const MapGrid& grid);
// The side views of the given faces (both horizontal axes of each) pooled with their signs.
StressMap pooled_side_view(const StressSample& sample, std::span<const SignedFace> faces, const MapGrid& grid);
// The same for several fields: result f is pooled_side_view of fields[f].
std::vector<StressMap> pooled_side_views(const StressSample& geometry, StressFields fields,
                                         std::span<const SignedFace> faces, const MapGrid& grid);


}  // namespace gp
