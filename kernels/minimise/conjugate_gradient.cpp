#include "kernels/minimise/conjugate_gradient.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "kernels/core/parallel.hpp"

namespace gp {

void CgParams::validate() const {
  if (!(std::isfinite(rel_tol) && rel_tol > 0 && rel_tol < 1))
    throw std::invalid_argument("linear solve rel_tol must lie in (0, 1)");
}

std::string CgResult::describe(const CgParams& params) const {
  std::ostringstream s;
  s.precision(3);
  switch (status) {
    case CgStatus::converged:
      s << "converged: relative residual " << rel_residual << " < " << params.rel_tol << " in " << iterations
        << " iterations";
      break;
    case CgStatus::max_iterations:
      s << "did not converge: relative residual " << rel_residual << " > " << params.rel_tol << " after "
        << iterations << " iterations";
      if (rel_residual <= round_off_residual)
        s << "; the residual is at round-off, and rel_tol lies below what double precision reaches";
      break;
    case CgStatus::breakdown:
      if (rel_residual <= round_off_residual) {  // the tolerance is at fault, not the network
        s << "lost curvature to round-off at iteration " << iterations << " with relative residual "
          << rel_residual << ": rel_tol = " << params.rel_tol << " lies below what double precision reaches";
        break;
      }
      s << "broke down at iteration " << iterations << " (non-positive curvature or NaN: the contact "
        << "network is not rigid or the state is not a minimum), relative residual " << rel_residual;
      break;
    case CgStatus::round_off_floor:
      s << "stopped at the round-off floor: relative residual " << rel_residual << " after " << iterations
        << " iterations does not fall further, and rel_tol = " << params.rel_tol
        << " lies below what double precision reaches";
      break;
    case CgStatus::cancelled:
      s << "cancelled at iteration " << iterations;
      break;
  }
  return s.str();
}

void require_converged(const CgResult& result, const CgParams& params, const std::string& context) {
  if (result.status == CgStatus::cancelled) throw Cancelled(context + ": cancelled");
  if (!result.converged()) throw SolverError(context + ": " + result.describe(params));
}

namespace {

double dot(std::span<const double> a, std::span<const double> b) {
  return reduce_particles(
      a.size() / 3, 0.0,
      [&](std::size_t i, double& s) { s += a[3 * i] * b[3 * i] + a[3 * i + 1] * b[3 * i + 1] + a[3 * i + 2] * b[3 * i + 2]; },
      [](double& s, double t) { s += t; });
}

// Removes the mean over active particles (the rigid translation) and zeroes inactive rows.
void project(std::span<double> v, const std::vector<bool>& active) {
  const std::size_t n = active.size();
  struct Sum {
    double x = 0, y = 0, z = 0;
    std::size_t count = 0;
  };
  const Sum s = reduce_particles(
      n, Sum{},
      [&](std::size_t i, Sum& a) {
        if (!active[i]) return;
        a.x += v[3 * i];
        a.y += v[3 * i + 1];
        a.z += v[3 * i + 2];
        ++a.count;
      },
      [](Sum& a, const Sum& b) {
        a.x += b.x;
        a.y += b.y;
        a.z += b.z;
        a.count += b.count;
      });
  const double c = s.count ? 1.0 / static_cast<double>(s.count) : 0.0;
  const Vec3 mean{s.x * c, s.y * c, s.z * c};
  for_each_particle(n, [&](std::size_t i) { store3(v, i, active[i] ? load3(v, i) - mean : Vec3{}); });
}

// Inverse diagonal blocks; identity where a block is singular (cannot happen for a particle
// with >= 4 load-bearing contacts, but a preconditioner must never inject NaN).
std::vector<Block3> inverse_blocks(const HessianOperator& h) {
  const std::size_t n = h.dimension() / 3;
  std::vector<Block3> inv(n, Block3{1, 1, 1, 0, 0, 0});
  for_each_particle(n, [&](std::size_t i) {
    if (!h.active()[i]) return;
    const Block3& k = h.diagonal_block(i);
    Eigen::Matrix3d m;
    m << k[0], k[3], k[4], k[3], k[1], k[5], k[4], k[5], k[2];
    Eigen::Matrix3d mi;
    bool invertible = false;
    double det = 0;
    m.computeInverseAndDetWithCheck(mi, det, invertible, 1e-300);
    if (invertible && std::isfinite(mi.sum())) inv[i] = {mi(0, 0), mi(1, 1), mi(2, 2), mi(0, 1), mi(0, 2), mi(1, 2)};
  });
  return inv;
}

// What one fused CG pass accumulates: |r|^2, r.z for z = M r, and the active sums of z and r.
// z's projection z' = z - mean (over the active particles) then needs no pass of its own:
// r.z' = r.z - mean . (sum of active r). Each field adds the same per-particle terms in the
// same fixed tree as a separate reduction would.
struct PassSums {
  double rr = 0, rz = 0;
  Vec3 z, r;
};

void join(PassSums& a, const PassSums& b) {
  a.rr += b.rr;
  a.rz += b.rz;
  a.z += b.z;
  a.r += b.r;
}

}  // namespace

CgResult solve_cg(const HessianOperator& h, std::span<const double> b_in, std::span<double> x,
                  const CgParams& params) {
  params.validate();
  const auto start = std::chrono::steady_clock::now();
  const std::size_t dim = h.dimension(), n = dim / 3;
  const std::vector<bool>& active = h.active();
  const auto n_active = static_cast<double>(std::count(active.begin(), active.end(), true));
  const std::size_t max_iter = params.max_iterations ? params.max_iterations : 10 * dim;
  std::vector<double> b(b_in.begin(), b_in.end()), r(dim), z(dim), d(dim), hd(dim);
  project(b, active);
  project(x, active);
  const std::vector<Block3> inv = params.precondition ? inverse_blocks(h) : std::vector<Block3>{};
  // z_i = M r_i, accumulating the sums of the pass.
  auto precondition = [&](std::size_t i, const Vec3& ri, PassSums& acc) {
    acc.rr += dot(ri, ri);
    const Vec3 zi = params.precondition ? apply_block(inv[i], ri) : ri;
    store3(z, i, zi);
    acc.rz += dot(ri, zi);
    if (active[i]) {
      acc.z += zi;
      acc.r += ri;
    }
  };
  auto mean_of_z = [&](const PassSums& s) { return n_active > 0 ? (1.0 / n_active) * s.z : Vec3{}; };
  auto projected_rz = [&](const PassSums& s) { return s.rz - dot(mean_of_z(s), s.r); };
  // d = z' + beta d with z' = z projected (its active mean removed, rattlers zeroed), in one
  // pass; a restart (no beta) sets d = z' without reading the old d.
  auto new_direction = [&](const PassSums& s, std::optional<double> beta) {
    const Vec3 mean = mean_of_z(s);
    for_each_particle(n, [&](std::size_t i) {
      const Vec3 zi = active[i] ? load3(z, i) - mean : Vec3{};
      store3(d, i, beta ? zi + *beta * load3(d, i) : zi);
    });
  };
  auto true_residual = [&] {
    h.apply(x, hd);
    for (std::size_t c = 0; c < dim; ++c) r[c] = b[c] - hd[c];
    project(r, active);
  };
  const double b_norm = std::sqrt(dot(b, b));
  CgResult result;
  auto finish = [&](CgStatus status) {
    true_residual();
    result.rel_residual = b_norm > 0 ? std::sqrt(dot(r, r)) / b_norm : 0.0;
    result.status = status;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  if (b_norm == 0) {
    std::fill(x.begin(), x.end(), 0.0);
    return finish(CgStatus::converged);
  }

  // r = b - H x from scratch, d = z; also used to restart when the recursive residual has
  // drifted below the target while the true one has not. Returns |r|^2.
  double rz = 0;
  auto restart = [&] {
    true_residual();
    const PassSums s = reduce_particles(
        n, PassSums{}, [&](std::size_t i, PassSums& acc) { precondition(i, load3(r, i), acc); }, join);
    rz = projected_rz(s);
    new_direction(s, std::nullopt);
    return s.rr;
  };
  double rr = restart();
  const double target = params.rel_tol * b_norm;
  int restarts = 0;
  // Three passes over the vectors per iteration: H d with d.Hd; the x and r updates with
  // z = M r and its sums; the new direction from the projected z.
  for (std::size_t it = 0; it < max_iter; ++it) {
    if (cancel_requested(params.cancel)) return finish(CgStatus::cancelled);
    if (std::sqrt(rr) <= target) {
      rr = restart();
      if (std::sqrt(rr) <= target) return finish(CgStatus::converged);
      if (++restarts > 5) return finish(CgStatus::round_off_floor);
    }
    const double curvature = h.apply_and_dot(d, hd);
    if (!(curvature > 0) || !std::isfinite(rz)) return finish(CgStatus::breakdown);
    const double alpha = rz / curvature;
    const PassSums s = reduce_particles(
        n, PassSums{},
        [&](std::size_t i, PassSums& acc) {
          const Vec3 xi = load3(x, i) + alpha * load3(d, i), ri = load3(r, i) - alpha * load3(hd, i);
          store3(x, i, xi);
          store3(r, i, ri);
          precondition(i, ri, acc);
        },
        join);
    rr = s.rr;
    const double rz_next = projected_rz(s);
    const double beta = rz_next / rz;
    rz = rz_next;
    new_direction(s, beta);
    ++result.iterations;
  }
  return finish(CgStatus::max_iterations);
}

}  // namespace gp
