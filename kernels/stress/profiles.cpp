#include "kernels/stress/profiles.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "kernels/core/format.hpp"
#include "kernels/stress/own_field.hpp"

namespace gp {
namespace {

void require_spec(const ProfileSpec& s, double L) {
  if (!(s.depth >= 0 && s.depth <= L / 2))
    throw std::invalid_argument("depth " + format_number(s.depth) + " must lie in [0, L/2 = " + format_number(L / 2) + "]");
  if (!(s.slab > 0 && s.slab <= L))
    throw std::invalid_argument("slab " + format_number(s.slab) + " must lie in (0, L = " + format_number(L) + "]");
  if (!(s.strip > 0 && s.strip <= L))
    throw std::invalid_argument("strip " + format_number(s.strip) + " must lie in (0, L = " + format_number(L) + "]");
  // Beyond L/4 the periodic images of one particle overlap within two widths of each other.
  if (!(s.width > 0 && s.width <= L / 4))
    throw std::invalid_argument("coarse-graining width " + format_number(s.width) + " must lie in (0, L/4 = " +
                                format_number(L / 4) + "]");
}

// Weighted sums of several fields on the grid x_k = (first + k) step. add() spreads one
// particle at coordinate c (already the right image) over the grid points within the
// Gaussian's reach, its Gaussian weight computed once for all fields.
class Smoother {
 public:
  Smoother(std::ptrdiff_t first, std::size_t n, double width, std::size_t fields)
      : first_(first), width_(width), fields_(fields), sum_wv_(n * fields, 0.0), sum_w_(n, 0.0) {}

  // values[f]: the particle's value in field f.
  void add(double c, double weight, std::span<const double> values) {
    const double reach = gaussian_reach * width_;
    const auto lo = static_cast<std::ptrdiff_t>(std::ceil((c - reach) / profile_step)) - first_;
    const auto hi = static_cast<std::ptrdiff_t>(std::floor((c + reach) / profile_step)) - first_;
    const auto n = static_cast<std::ptrdiff_t>(sum_w_.size());
    // Normalised 1D density, so that the weight is a volume per unit length.
    const double norm = 1.0 / (std::sqrt(2 * std::numbers::pi) * width_);
    for (std::ptrdiff_t k = std::max<std::ptrdiff_t>(lo, 0); k <= std::min(hi, n - 1); ++k) {
      const double d = x(static_cast<std::size_t>(k)) - c;
      if (std::abs(d) > reach) continue;
      const double g = weight * norm * std::exp(-d * d / (2 * width_ * width_));
      sum_w_[static_cast<std::size_t>(k)] += g;
      double* sums = &sum_wv_[static_cast<std::size_t>(k) * fields_];
      for (std::size_t f = 0; f < fields_; ++f) sums[f] += g * values[f];
    }
  }

  std::vector<Profile1D> finish() && {
    std::vector<Profile1D> out(fields_);
    for (std::size_t f = 0; f < fields_; ++f) {
      Profile1D& p = out[f];
      for (std::size_t k = 0; k < sum_w_.size(); ++k) {
        p.x.push_back(x(k));
        p.value.push_back(sum_w_[k] > 0 ? sum_wv_[k * fields_ + f] / sum_w_[k] : std::numeric_limits<double>::quiet_NaN());
      }
      p.weight = sum_w_;
    }
    return out;
  }

 private:
  // Integer index times the step, so that index -k gives exactly minus index k.
  double x(std::size_t k) const { return static_cast<double>(first_ + static_cast<std::ptrdiff_t>(k)) * profile_step; }

  std::ptrdiff_t first_;
  double width_;
  std::size_t fields_;
  std::vector<double> sum_wv_;  // per grid point k, per field f: [k * fields + f]
  std::vector<double> sum_w_;
};

// Each field's sigma^{ee} of slab particle q times `sign` into `values`.
void field_values(StressFields fields, const SlabParticle& q, Face face, double sign, std::vector<double>& values) {
  for (std::size_t f = 0; f < fields.size(); ++f) values[f] = sign * fields[f][q.index][face_axis(face)];
}

std::array<double, 3> mean_normal(std::span<const SymTensor> stress) {
  if (stress.empty()) throw std::invalid_argument("mean_normal_stress: the sample holds no particle");
  std::array<double, 3> sum{0, 0, 0};
  for (const SymTensor& s : stress)
    for (int a = 0; a < 3; ++a) sum[a] += s[a];
  for (double& v : sum) v /= static_cast<double>(stress.size());
  return sum;
}

// Largest grid index with k step <= L/2.
std::ptrdiff_t half_points(double L) { return static_cast<std::ptrdiff_t>(std::floor(L / 2 / profile_step)); }

}  // namespace

Profile1D coarse_grained_cut(const StressSample& sample, const ProfileSpec& spec,
                             std::span<const SignedFace> faces) {
  return std::move(coarse_grained_cuts(sample, own_field(sample), spec, faces).front());
}

std::vector<Profile1D> coarse_grained_cuts(const StressSample& geometry, StressFields fields, const ProfileSpec& spec,
                                           std::span<const SignedFace> faces) {
  const double L = geometry.box.L;
  require_spec(spec, L);
  check_fields(geometry, fields);
  const std::ptrdiff_t K = half_points(L);
  Smoother smooth(-K, static_cast<std::size_t>(2 * K + 1), spec.width, fields.size());
  std::vector<double> values(fields.size());
  std::size_t count = 0;
  for (const SignedFace& f : faces)
    for (const SlabParticle& q : face_slab_positions(geometry, f.face, spec.depth, spec.slab)) {
      if (!(std::abs(q.v) < spec.strip / 2)) continue;
      ++count;
      field_values(fields, q, f.face, f.sign, values);
      // u in [-L/2, L/2) and the grid in [-L/2, L/2]: image m is at least (|m| - 1) L away,
      // so with the reach 5 w <= 1.25 L images up to |m| = 2 can count.
      for (int m = -2; m <= 2; ++m) smooth.add(q.u + m * L, q.weight, values);
    }
  const double needed = min_strip_particles_per_width * L / spec.width;
  if (static_cast<double>(count) < needed)
    throw std::invalid_argument("strip " + format_number(spec.strip) + " holds " + std::to_string(count) +
                                " particles at depth " + format_number(spec.depth) + " (" +
                                (faces.size() == 6 ? std::string("six") : std::to_string(faces.size())) +
                                " faces), fewer than " +
                                format_number(min_strip_particles_per_width) + " per coarse-graining width (" +
                                format_number(std::ceil(needed)) + " for w = " + format_number(spec.width) + ")");
  return std::move(smooth).finish();
}

Profile1D coarse_grained_radial(const StressSample& sample, const ProfileSpec& spec,
                                std::span<const SignedFace> faces) {
  return std::move(coarse_grained_radials(sample, own_field(sample), spec, faces).front());
}

std::vector<Profile1D> coarse_grained_radials(const StressSample& geometry, StressFields fields,
                                              const ProfileSpec& spec, std::span<const SignedFace> faces) {
  require_spec(spec, geometry.box.L);
  check_fields(geometry, fields);
  Smoother smooth(0, static_cast<std::size_t>(half_points(geometry.box.L) + 1), spec.width, fields.size());
  std::vector<double> values(fields.size());
  for (const SignedFace& f : faces)
    for (const SlabParticle& q : face_slab_positions(geometry, f.face, spec.depth, spec.slab)) {
      field_values(fields, q, f.face, f.sign, values);
      smooth.add(std::hypot(q.u, q.v), q.weight, values);
    }
  return std::move(smooth).finish();
}

std::array<double, 3> mean_normal_stress(const StressSample& sample) { return mean_normal(sample.stress); }

double slab_background(const StressSample& sample, double depth, double slab, std::span<const SignedFace> faces) {
  return slab_backgrounds(sample, own_field(sample), depth, slab, faces).front();
}

std::vector<double> slab_backgrounds(const StressSample& geometry, StressFields fields, double depth, double slab,
                                     std::span<const SignedFace> faces) {
  check_fields(geometry, fields);
  std::vector<std::array<double, 3>> b;
  for (std::span<const SymTensor> field : fields) b.push_back(mean_normal(field));
  std::vector<double> sum_wb(fields.size(), 0.0), signed_b(fields.size());
  double sum_w = 0;
  for (const SignedFace& f : faces) {
    for (std::size_t k = 0; k < fields.size(); ++k) signed_b[k] = f.sign * b[k][face_axis(f.face)];
    for (const SlabParticle& q : face_slab_positions(geometry, f.face, depth, slab)) {
      for (std::size_t k = 0; k < fields.size(); ++k) sum_wb[k] += q.weight * signed_b[k];
      sum_w += q.weight;
    }
  }
  std::vector<double> out(fields.size(), std::numeric_limits<double>::quiet_NaN());
  if (sum_w > 0)
    for (std::size_t k = 0; k < fields.size(); ++k) out[k] = sum_wb[k] / sum_w;
  return out;
}

void rescale(Profile1D& profile, double h, double F) {
  if (!(std::isfinite(h) && h > 0)) throw std::invalid_argument("depth h " + format_number(h) + " must be positive");
  if (!(std::isfinite(F) && F > 0))
    throw std::invalid_argument("source force F " + format_number(F) + " must be positive");
  const double factor = h * h / F;
  for (double& v : profile.value) v *= factor;
}

}  // namespace gp
