#pragma once
// Cancellation of the long solver loops (FIRE, conjugate gradients, the Newton finish).
//
// The caller owns a CancelFlag, usually set from a signal handler (SIGINT, SIGTERM), and hands
// its address to the solvers through their parameter structs (FireParams::cancel,
// CgParams::cancel). Each solver reads it once per iteration (a relaxed atomic load, nothing
// next to a force evaluation) and returns at once with status `cancelled`, leaving a valid
// state that is not converged. A null pointer means "never cancelled".
#include <atomic>
#include <stdexcept>

namespace gp {

using CancelFlag = std::atomic<bool>;
static_assert(CancelFlag::is_always_lock_free, "the flag is set from a signal handler");

inline bool cancel_requested(const CancelFlag* flag) {
  return flag != nullptr && flag->load(std::memory_order_relaxed);
}

// Thrown (by require_converged and by the pipeline) when a computation stopped because it was
// asked to: not a failure of the computation, and its result must not be kept.
struct Cancelled : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace gp
