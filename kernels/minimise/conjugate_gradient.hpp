#pragma once
// Preconditioned conjugate gradients for H x = b with the contact Hessian (hessian.hpp), restricted to the
// active (non-rattler) particles and orthogonal to the three rigid translations, which are
// H's zero modes in a periodic box. b must have zero net force over the active particles
// (it is projected to make sure). The preconditioner is block Jacobi: the inverse of each
// particle's 3x3 diagonal block.
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>

#include "kernels/interaction/hessian.hpp"
#include "kernels/minimise/cancellation.hpp"

namespace gp {

struct CgParams {
  double rel_tol = 1e-10;           // stop when |b - H x| <= rel_tol |b| (true residual)
  std::size_t max_iterations = 0;   // 0: ten times the dimension
  bool precondition = true;         // block Jacobi
  const CancelFlag* cancel = nullptr;  // read every iteration: status cancelled once set
  void validate() const;
};

// round_off_floor: the residual stopped falling at the limit of double precision, above a
// rel_tol too small to reach (the recursive residual met it and the true one did not, five
// restarts in a row). A breakdown (lost curvature or NaN) or an iteration limit at a true
// relative residual below round_off_residual is described as the same limit, not as a network
// that is not rigid.
enum class CgStatus { converged, max_iterations, breakdown, round_off_floor, cancelled };
inline constexpr double round_off_residual = 1e-8;

struct CgResult {
  CgStatus status = CgStatus::max_iterations;
  std::size_t iterations = 0;
  double rel_residual = 0;          // |b - H x| / |b|, recomputed from x at the end
  double seconds = 0;
  bool converged() const { return status == CgStatus::converged; }
  std::string describe(const CgParams& params) const;
};

struct SolverError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Solves into x (3N, initial guess used as given, projected). Never throws for numerical
// reasons; the status says what happened (see require_converged, which throws Cancelled for a
// cancelled solve and SolverError for any other that did not converge).
CgResult solve_cg(const HessianOperator& h, std::span<const double> b, std::span<double> x,
                  const CgParams& params);
void require_converged(const CgResult& result, const CgParams& params, const std::string& context);

}  // namespace gp
