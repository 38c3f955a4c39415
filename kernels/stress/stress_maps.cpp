#include "kernels/stress/stress_maps.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "kernels/core/format.hpp"
#include "kernels/stress/own_field.hpp"

namespace gp {
namespace {

// The sample's box, positions, weights and source.
void require_geometry(const StressSample& s) {
  const double L = s.box.L;
  if (!(std::isfinite(L) && L > 0))
    throw std::invalid_argument("box side L = " + format_number(L) + " must be positive");
  const std::size_t n = s.weights.size();
  if (s.positions.size() != 3 * n)
    throw std::invalid_argument("positions has " + std::to_string(s.positions.size()) +
                                " entries, expected 3 x " + std::to_string(n) + " weights");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(std::isfinite(s.weights[i]) && s.weights[i] >= 0))
      throw std::invalid_argument("weight of particle " + std::to_string(i) + " = " + format_number(s.weights[i]) +
                                  " must be finite and >= 0");
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(s.positions[3 * i + a]))
        throw std::invalid_argument("position of particle " + std::to_string(i) + " is not finite");
  }
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(s.source[a])) throw std::invalid_argument("source position is not finite");
}

// Each field: one finite tensor per weight. The messages name the field when there are several.
void require_fields(StressFields fields, std::size_t n) {
  if (fields.empty()) throw std::invalid_argument("no stress field to map");
  for (std::size_t f = 0; f < fields.size(); ++f) {
    const std::string which = fields.size() == 1 ? "stress" : "stress field " + std::to_string(f);
    if (fields[f].size() != n)
      throw std::invalid_argument(which + " has " + std::to_string(fields[f].size()) +
                                  " tensors, expected one per weight (" + std::to_string(n) + ")");
    for (std::size_t i = 0; i < n; ++i)
      for (double c : fields[f][i])
        if (!std::isfinite(c))
          throw std::invalid_argument(which + " of particle " + std::to_string(i) + " is not finite");
  }
}

void require_sample(const StressSample& s, StressFields fields) {
  require_geometry(s);
  require_fields(fields, s.weights.size());
}

void require_grid(const MapGrid& g, double L) {
  if (!(g.pixel > 0)) throw std::invalid_argument("pixel " + format_number(g.pixel) + " must be positive");
  if (g.pixel > L / 2) throw std::invalid_argument("pixel " + format_number(g.pixel) + " exceeds L/2 = " + format_number(L / 2));
  if (!(g.slab > 0)) throw std::invalid_argument("slab " + format_number(g.slab) + " must be positive");
  if (g.slab > L) throw std::invalid_argument("slab " + format_number(g.slab) + " exceeds L = " + format_number(L));
  if (!(g.gaussian_width >= 0))
    throw std::invalid_argument("gaussian_width " + format_number(g.gaussian_width) + " must be >= 0");
  // Beyond L/2 a truncated Gaussian would reach one pixel through two periodic images.
  if (gaussian_reach * g.gaussian_width > L / 2)
    throw std::invalid_argument("gaussian_width " + format_number(g.gaussian_width) + ": its reach " +
                                format_number(gaussian_reach) + " w exceeds L/2 = " + format_number(L / 2));
}

void require_depth(double depth, double L) {
  if (!(depth >= 0)) throw std::invalid_argument("depth " + format_number(depth) + " must be >= 0");
  if (depth > L / 2) throw std::invalid_argument("depth " + format_number(depth) + " exceeds L/2 = " + format_number(L / 2));
}

// The slab of the per-particle listings: a thickness in (0, L].
void require_slab(double slab, double L) {
  if (!(slab > 0 && slab <= L))
    throw std::invalid_argument("slab " + format_number(slab) + " must lie in (0, L = " + format_number(L) + "]");
}

// Largest centre index: the smallest K with (K + 1/2) p > L/2, so the grid covers the box.
std::ptrdiff_t half_count(double pixel, double L) {
  return static_cast<std::ptrdiff_t>(std::floor(L / (2 * pixel) + 0.5));
}

struct Frame {
  int normal;   // axis n of the face direction
  double sign;  // s: +1 on the plus faces, -1 on the minus faces
};

Frame frame_of(Face face) {
  switch (face) {
    case Face::px: return {0, 1.0};
    case Face::mx: return {0, -1.0};
    case Face::py: return {1, 1.0};
    case Face::my: return {1, -1.0};
    case Face::pz: return {2, 1.0};
    case Face::mz: return {2, -1.0};
  }
  throw std::invalid_argument("unknown face");
}

// A particle in a face frame: depth s r_n, in-plane (u, v) = s (r_{n+1}, r_{n+2}). Its
// mapped value is sigma^{nn} of each field (SymTensor stores xx, yy, zz first).
struct FramePoint {
  double depth, u, v, weight;
};

FramePoint to_frame(const StressSample& s, std::size_t i, const Frame& f) {
  const Vec3 r = s.box.minimum_image(load3(s.positions, i) - s.source);
  const auto n = static_cast<std::size_t>(f.normal);
  return {f.sign * r[n], f.sign * r[(n + 1) % 3], f.sign * r[(n + 2) % 3], s.weights[i]};
}

// Weighted sums of several fields on one pixel grid. Offsets from pixel centres are
// minimum-imaged, so every pixel sees the nearest periodic image of each particle: that is
// what fills the outermost pixels, which reach past +-L/2, from both sides. The pixels a
// particle reaches and their kernel weights are found once for all fields; each field's sum
// at a pixel takes the particles in the order they are added.
class Accumulator {
 public:
  Accumulator(const PeriodicBox& box, const MapGrid& grid, std::ptrdiff_t first_u, std::size_t nu,
              std::ptrdiff_t first_v, std::size_t nv, std::size_t fields)
      : box_(box), grid_(grid), fields_(fields) {
    map_.nu = nu;
    map_.nv = nv;
    map_.pixel = grid.pixel;
    map_.first_u = first_u;
    map_.first_v = first_v;
    map_.weight.assign(nu * nv, 0.0);
    sum_wv_.assign(fields * nu * nv, 0.0);
  }

  // values[f]: the particle's value in field f.
  void add(double u, double v, double weight, std::span<const double> values) {
    hits(u, map_.first_u, map_.nu, hu_);
    hits(v, map_.first_v, map_.nv, hv_);
    const double w = grid_.gaussian_width;
    const double reach2 = (gaussian_reach * w) * (gaussian_reach * w);
    // Pixel area times the normalised 2D Gaussian density: total spread weight ~ weight.
    const double norm = w > 0 ? grid_.pixel * grid_.pixel / (2 * std::numbers::pi * w * w) : 1.0;
    for (const Hit& b : hv_)
      for (const Hit& a : hu_) {
        double g = 1.0;
        if (w > 0) {
          const double r2 = a.offset * a.offset + b.offset * b.offset;
          if (r2 > reach2) continue;
          g = norm * std::exp(-r2 / (2 * w * w));
        }
        const std::size_t k = b.index * map_.nu + a.index;
        const double wg = weight * g;
        map_.weight[k] += wg;
        double* sums = &sum_wv_[k * fields_];
        for (std::size_t f = 0; f < fields_; ++f) sums[f] += wg * values[f];
      }
  }

  std::vector<StressMap> finish() && {
    std::vector<StressMap> maps(fields_, map_);
    for (std::size_t f = 0; f < fields_; ++f) {
      StressMap& m = maps[f];
      m.value.resize(m.weight.size());
      for (std::size_t k = 0; k < m.weight.size(); ++k)
        m.value[k] = m.weight[k] > 0 ? sum_wv_[k * fields_ + f] / m.weight[k] : std::numeric_limits<double>::quiet_NaN();
    }
    return maps;
  }

 private:
  struct Hit {
    std::size_t index;  // pixel index along the axis
    double offset;      // pixel centre minus coordinate, minimum image
  };

  // Pixels along one axis that coordinate x reaches: its cell [c - p/2, c + p/2) for plain
  // binning, every centre within the Gaussian's reach otherwise.
  void hits(double x, std::ptrdiff_t first, std::size_t n, std::vector<Hit>& out) const {
    out.clear();
    const double p = grid_.pixel;
    const double reach = gaussian_reach * grid_.gaussian_width;
    for (std::size_t k = 0; k < n; ++k) {
      const double c = static_cast<double>(first + static_cast<std::ptrdiff_t>(k)) * p;
      const double d = box_.minimum_image(c - x);
      const bool in = grid_.gaussian_width > 0 ? std::abs(d) <= reach : (d > -p / 2 && d <= p / 2);
      if (in) out.push_back({k, d});
    }
  }

  PeriodicBox box_;
  MapGrid grid_;
  std::size_t fields_;
  StressMap map_;               // the grid and the summed weights, shared by the fields
  std::vector<double> sum_wv_;  // per pixel k, per field f: [k * fields + f]
  std::vector<Hit> hu_, hv_;    // scratch, reused across particles
};

Accumulator face_accumulator(const StressSample& s, const MapGrid& grid, std::size_t fields) {
  const std::ptrdiff_t K = half_count(grid.pixel, s.box.L);
  const auto n = static_cast<std::size_t>(2 * K + 1);
  return Accumulator(s.box, grid, -K, n, -K, n, fields);
}

Accumulator side_accumulator(const StressSample& s, const MapGrid& grid, std::size_t fields) {
  const std::ptrdiff_t K = half_count(grid.pixel, s.box.L);
  return Accumulator(s.box, grid, -K, static_cast<std::size_t>(2 * K + 1), 0,
                     static_cast<std::size_t>(K + 1), fields);
}

// Calls visit(i, q, offset) for every particle of the face slab |s r_n - h| < slab/2, in
// index order: the selection face_map bins and face_slab lists.
template <class Visit>
void for_face_slab(const StressSample& s, Face face, double depth, double slab, Visit&& visit) {
  const Frame f = frame_of(face);
  for (std::size_t i = 0; i < s.weights.size(); ++i) {
    const FramePoint q = to_frame(s, i, f);
    // Periodic distance to the plane: a slab that crosses L/2 continues on the far side.
    const double offset = s.box.minimum_image(q.depth - depth);
    if (!(std::abs(offset) < slab / 2)) continue;
    visit(i, q, offset);
  }
}

// Likewise for a side slab |across| < slab/2: visit(i, q, along, across).
template <class Visit>
void for_side_slab(const StressSample& s, Face face, SideAxis horizontal, double slab, Visit&& visit) {
  const Frame f = frame_of(face);
  for (std::size_t i = 0; i < s.weights.size(); ++i) {
    const FramePoint q = to_frame(s, i, f);
    const double along = horizontal == SideAxis::u ? q.u : q.v;
    const double across = horizontal == SideAxis::u ? q.v : q.u;
    if (!(std::abs(across) < slab / 2)) continue;
    visit(i, q, along, across);
  }
}

// Each field's sigma^{nn} of particle i times `sign` (1.0 leaves their bits) into `values`.
void field_values(StressFields fields, std::size_t i, std::size_t n, double sign, std::vector<double>& values) {
  for (std::size_t f = 0; f < fields.size(); ++f) values[f] = sign * fields[f][i][n];
}

// The face's slab particles binned, values times `sign`.
void add_face(const StressSample& s, StressFields fields, Face face, double depth, const MapGrid& grid,
              Accumulator& acc, double sign = 1.0) {
  std::vector<double> values(fields.size());
  for_face_slab(s, face, depth, grid.slab, [&](std::size_t i, const FramePoint& q, double) {
    field_values(fields, i, face_axis(face), sign, values);
    acc.add(q.u, q.v, q.weight, values);
  });
}

void add_side(const StressSample& s, StressFields fields, Face face, SideAxis horizontal, const MapGrid& grid,
              Accumulator& acc, double sign = 1.0) {
  std::vector<double> values(fields.size());
  for_side_slab(s, face, horizontal, grid.slab, [&](std::size_t i, const FramePoint& q, double along, double) {
    field_values(fields, i, face_axis(face), sign, values);
    acc.add(along, q.depth, q.weight, values);
  });
}

}  // namespace

std::vector<double> volume_weights(const std::vector<double>& diameters) {
  std::vector<double> w(diameters.size());
  for (std::size_t i = 0; i < diameters.size(); ++i) {
    const double d = diameters[i];
    if (!(std::isfinite(d) && d > 0))
      throw std::invalid_argument("diameter of particle " + std::to_string(i) + " = " + format_number(d) +
                                  " must be positive");
    w[i] = std::numbers::pi * d * d * d / 6;
  }
  return w;
}

StressMap face_map(const StressSample& sample, Face face, double depth, const MapGrid& grid) {
  return std::move(face_maps(sample, own_field(sample), face, depth, grid).front());
}

std::vector<StressMap> face_maps(const StressSample& geometry, StressFields fields, Face face, double depth,
                                 const MapGrid& grid) {
  require_sample(geometry, fields);
  require_grid(grid, geometry.box.L);
  require_depth(depth, geometry.box.L);
  Accumulator acc = face_accumulator(geometry, grid, fields.size());
  add_face(geometry, fields, face, depth, grid, acc);
  return std::move(acc).finish();
}

std::vector<SlabParticle> face_slab(const StressSample& sample, Face face, double depth, double slab) {
  require_sample(sample, own_field(sample));
  std::vector<SlabParticle> out = face_slab_positions(sample, face, depth, slab);
  const std::size_t n = face_axis(face);
  for (SlabParticle& q : out) q.sigma = sample.stress[q.index][n];
  return out;
}

std::vector<SlabParticle> face_slab_positions(const StressSample& geometry, Face face, double depth, double slab) {
  require_geometry(geometry);
  require_depth(depth, geometry.box.L);
  require_slab(slab, geometry.box.L);
  std::vector<SlabParticle> out;
  for_face_slab(geometry, face, depth, slab, [&](std::size_t i, const FramePoint& q, double offset) {
    out.push_back({i, q.u, q.v, offset, q.weight, std::numeric_limits<double>::quiet_NaN()});
  });
  return out;
}

void check_fields(const StressSample& geometry, StressFields fields) { require_sample(geometry, fields); }

std::vector<SlabParticle> side_slab(const StressSample& sample, Face face, SideAxis horizontal, double slab) {
  require_sample(sample, own_field(sample));
  require_slab(slab, sample.box.L);
  std::vector<SlabParticle> out;
  const std::size_t n = face_axis(face);
  for_side_slab(sample, face, horizontal, slab, [&](std::size_t i, const FramePoint& q, double along, double across) {
    out.push_back({i, along, q.depth, across, q.weight, sample.stress[i][n]});
  });
  return out;
}

StressMap six_face_mean(const StressSample& sample, double depth, const MapGrid& grid) {
  return pooled_face_map(sample, six_faces, depth, grid);
}

StressMap pooled_face_map(const StressSample& sample, std::span<const SignedFace> faces, double depth,
                          const MapGrid& grid) {
  return std::move(pooled_face_maps(sample, own_field(sample), faces, depth, grid).front());
}

std::vector<StressMap> pooled_face_maps(const StressSample& geometry, StressFields fields,
                                        std::span<const SignedFace> faces, double depth, const MapGrid& grid) {
  require_sample(geometry, fields);
  require_grid(grid, geometry.box.L);
  require_depth(depth, geometry.box.L);
  Accumulator acc = face_accumulator(geometry, grid, fields.size());
  for (const SignedFace& f : faces) add_face(geometry, fields, f.face, depth, grid, acc, f.sign);
  return std::move(acc).finish();
}

StressMap side_view(const StressSample& sample, Face face, SideAxis horizontal, const MapGrid& grid) {
  const auto fields = own_field(sample);
  require_sample(sample, fields);
  require_grid(grid, sample.box.L);
  Accumulator acc = side_accumulator(sample, grid, 1);
  add_side(sample, fields, face, horizontal, grid, acc);
  return std::move(std::move(acc).finish().front());
}

StressMap side_view(const StressSample& sample, const MapGrid& grid) {
  return pooled_side_view(sample, six_faces, grid);
}

StressMap pooled_side_view(const StressSample& sample, std::span<const SignedFace> faces, const MapGrid& grid) {
  return std::move(pooled_side_views(sample, own_field(sample), faces, grid).front());
}

std::vector<StressMap> pooled_side_views(const StressSample& geometry, StressFields fields,
                                         std::span<const SignedFace> faces, const MapGrid& grid) {
  require_sample(geometry, fields);
  require_grid(grid, geometry.box.L);
  Accumulator acc = side_accumulator(geometry, grid, fields.size());
  for (const SignedFace& f : faces)
    for (SideAxis horizontal : {SideAxis::u, SideAxis::v})
      add_side(geometry, fields, f.face, horizontal, grid, acc, f.sign);
  return std::move(acc).finish();
}

}  // namespace gp
