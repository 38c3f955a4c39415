#include "kernels/minimise/newton_polish.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include <Eigen/Dense>

#include "kernels/minimise/conjugate_gradient.hpp"
#include "kernels/interaction/contacts.hpp"
#include "kernels/interaction/forces.hpp"
#include "kernels/interaction/hessian.hpp"
#include "kernels/core/parallel.hpp"
#include "kernels/interaction/contact_loop.hpp"

namespace gp {
namespace {

// F without the contacts that touch a rattler: the forces the non-rattlers will feel once the
// rattlers have left their contacts (at the minimum a rattler touches nothing, so the
// Hessian, which drops those bonds, and this right-hand side describe the same system).
template <ContactEvaluator Law>
void remove_rattler_contacts(const Packing& p, const NeighbourList& nlist, const Law& law,
                             const ContactNetwork& network, std::span<double> f) {
  const FastImage image(p.box.L);
  for (std::size_t r = 0; r < p.size(); ++r) {
    if (!network.rattler[r]) continue;
    store3(f, r, Vec3{});
    for_each_contact<Law>(p, nlist, image, r, Partners::all, [&](std::uint32_t j) { return bool(network.rattler[j]); },
                          [&](const Contact& c) {
                            const Vec3 n = (1.0 / c.distance()) * c.rij;
                            store3(f, c.j, load3(f, c.j) - law.force(c.overlap()) * n);  // r pushed j away
                          });
  }
}

// Moves a rattler by the shortest displacement that opens each contact c to a gap of its overlap,
// to first order: n_c . y = -2 overlap_c (least squares if over-determined). Merely closing the
// overlap would leave the pair at r = d_ij to round-off, in or out of contact by chance. Returns
// whether it had contacts.
template <ContactEvaluator Law>
bool free_rattler(Packing& p, const NeighbourList& nlist, std::size_t r) {
  std::vector<Vec3> normals;
  std::vector<double> overlaps;
  for_each_contact<Law>(p, nlist, FastImage(p.box.L), r, Partners::all, [&](const Contact& c) {
    normals.push_back((1.0 / c.distance()) * c.rij);
    overlaps.push_back(c.overlap());
  });
  if (normals.empty()) return false;
  Eigen::MatrixXd a(normals.size(), 3);
  Eigen::VectorXd b(normals.size());
  for (std::size_t c = 0; c < normals.size(); ++c) {
    a.row(static_cast<Eigen::Index>(c)) << normals[c].x, normals[c].y, normals[c].z;
    b(static_cast<Eigen::Index>(c)) = -2 * overlaps[c];
  }
  const Eigen::Vector3d y = a.completeOrthogonalDecomposition().solve(b);
  for (int c = 0; c < 3; ++c) p.positions[3 * r + c] = p.box.wrap(p.positions[3 * r + c] + y(c));
  return true;
}

// Frees the rattlers in index order, sweeping again while a sweep moved one: freeing a rattler
// can push it into another rattler. Serial: rattlers are a few per thousand particles.
template <ContactEvaluator Law>
void free_rattlers(Packing& p, const NeighbourList& nlist, const ContactNetwork& network) {
  constexpr int max_sweeps = 10;
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    bool moved = false;
    for (std::size_t r = 0; r < p.size(); ++r)
      if (network.rattler[r]) moved = free_rattler<Law>(p, nlist, r) || moved;
    if (!moved) return;
  }
}

}  // namespace

void NewtonParams::validate() const {
  if (!(std::isfinite(start_below) && start_below >= 0))
    throw std::invalid_argument("newton_below (the Newton hand-over) must be finite and non-negative");
  if (!(min_cg_tol > 0 && min_cg_tol < 1)) throw std::invalid_argument("Newton min_cg_tol must lie in (0, 1)");
  if (!(min_decrease > 0 && min_decrease < 1)) throw std::invalid_argument("Newton min_decrease must lie in (0, 1)");
  if (max_steps == 0) throw std::invalid_argument("Newton max_steps must be at least 1");
}

NewtonResult polish_newton(Packing& p, NeighbourList& nlist, const ContactLaw& law, double f_tol,
                           double max_force, const NewtonParams& params, std::span<const double> external,
                           const CancelFlag* cancel) {
  params.validate();
  NewtonResult out;
  out.max_force = max_force;
  const std::size_t n = p.size();
  std::vector<double> f(3 * n), dx(3 * n), before;
  compute_forces_only(p, nlist, law, f, external);
  while (!(out.max_force < f_tol)) {
    if (out.steps == params.max_steps) {
      out.stopped = "Newton step limit";
      break;
    }
    if (cancel_requested(cancel)) {
      out.cancelled = true;
      out.stopped = "cancelled";
      break;
    }
    const ContactNetwork network = contact_network(p, nlist, law);
    const HessianOperator h(p, nlist, law, network.non_rattlers());
    with_law(law, [&](const auto& l) { remove_rattler_contacts(p, nlist, l, network, f); });
    // Solve only as far as the next step needs: the linear residual 0.3 f_tol suffices for the
    // last step, and a looser solve costs fewer iterations while the quadratic term dominates.
    CgParams cg;
    cg.rel_tol = std::clamp(0.3 * f_tol / out.max_force, params.min_cg_tol, 0.1);
    cg.cancel = cancel;
    std::fill(dx.begin(), dx.end(), 0.0);
    const CgResult solve = solve_cg(h, f, dx, cg);
    out.cg_iterations += solve.iterations;
    if (solve.status == CgStatus::cancelled) {  // p is unchanged: the step was not taken
      out.cancelled = true;
      out.stopped = "cancelled";
      break;
    }
    if (solve.status == CgStatus::breakdown) {
      out.stopped = "CG broke down (the Hessian is not positive on the contacts)";
      break;
    }
    before = p.positions;
    const bool finite = reduce_particles(
        n, true,
        [&](std::size_t i, bool& ok) {
          for (std::size_t c = 3 * i; c < 3 * i + 3; ++c) {
            ok = ok && std::isfinite(dx[c]);
            p.positions[c] = p.box.wrap(p.positions[c] + dx[c]);
          }
        },
        [](bool& a, bool b) { a = a && b; });
    if (finite) {
      nlist.update(p);  // free_rattlers reads the neighbours at the stepped positions
      with_law(law, [&](const auto& l) { free_rattlers<std::decay_t<decltype(l)>>(p, nlist, network); });
      nlist.update(p);
    }
    const double trial = finite ? compute_forces_only(p, nlist, law, f, external) : 0.0;
    if (!finite || !(trial < params.min_decrease * out.max_force)) {
      p.positions = before;
      nlist.update(p);
      compute_forces_only(p, nlist, law, f, external);
      ++out.rejected;
      out.stopped = finite ? "a Newton step did not reduce max|F| enough" : "non-finite Newton step";
      break;
    }
    out.max_force = trial;
    ++out.steps;
  }
  out.converged = out.max_force < f_tol;
  return out;
}

}  // namespace gp
