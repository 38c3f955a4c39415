#include "kernels/minimise/lbfgs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "kernels/core/lanes.hpp"
#include "kernels/core/parallel.hpp"
#include "kernels/interaction/forces.hpp"
#include "kernels/minimise/fold.hpp"

namespace gp {

void LbfgsParams::validate() const {
  if (memory < 1 || memory > 16) throw std::invalid_argument("L-BFGS memory must lie in [1, 16]");
  if (!(std::isfinite(max_move) && max_move > 0)) throw std::invalid_argument("L-BFGS max_move must be finite and positive");
  if (max_backtracks < 1) throw std::invalid_argument("L-BFGS max_backtracks must be at least 1");
}

namespace {

constexpr std::size_t max_memory = 16;
constexpr std::size_t W = lane_count;
// Armijo's constant, on the trapezoid estimate of the energy change.
constexpr double armijo = 1e-4;
// A pair is kept only if s . y > curvature_floor |s| |y|: it must see positive curvature
// (else H would lose positive definiteness) well above the round-off of its dot product.
constexpr double curvature_floor = 1e-10;

// Lanes of a float array, widened (exactly) to double.
Lanes widen(const float* a) { return Lanes([&](auto k) { return static_cast<double>(a[k]); }); }

// The fixed-order sum of a vector accumulator: its lanes in lane order.
double lane_sum(const Lanes& v) {
  double s = 0;
  for (std::size_t l = 0; l < W; ++l) s += v[l];
  return s;
}

template <class T>
Lanes load_lanes(const T* a) {
  if constexpr (std::is_same_v<T, float>)
    return widen(a);
  else
    return Lanes(a, stdx::element_aligned);
}

// a . x and b . x over [0, len), in one sweep over x: each sum in two vector accumulators
// (elements c with c / W even, odd), so that four independent chains keep the adder busy;
// then the accumulators in order, their lanes in lane order, and the scalar tail. The order
// depends on len only, and reduce_particle_ranges' chunks on n only: the bits do not depend
// on the threads.
template <class X>
std::pair<double, double> dot2_range(const double* a, const double* b, const X* x, std::size_t len) {
  Lanes a0 = 0.0, a1 = 0.0, b0 = 0.0, b1 = 0.0;
  std::size_t c = 0;
  for (; c + 2 * W <= len; c += 2 * W) {
    const Lanes x0 = load_lanes(x + c), x1 = load_lanes(x + c + W);
    a0 += Lanes(a + c, stdx::element_aligned) * x0;
    a1 += Lanes(a + c + W, stdx::element_aligned) * x1;
    b0 += Lanes(b + c, stdx::element_aligned) * x0;
    b1 += Lanes(b + c + W, stdx::element_aligned) * x1;
  }
  double sa = lane_sum(a0) + lane_sum(a1), sb = lane_sum(b0) + lane_sum(b1);
  for (; c < len; ++c) {
    sa += a[c] * static_cast<double>(x[c]);
    sb += b[c] * static_cast<double>(x[c]);
  }
  return {sa, sb};
}

// The stored pairs (s_i, y_i), oldest first, in float (the recursion only preconditions the
// step; the forces, the step and the Armijo test are double), with the scalars the compact
// form needs: r(i, j) = s_i . y_j for i <= j (R, its diagonal D), yy(i, j) = y_i . y_j, and
// for the current F: fs(i) = s_i . F, fy(i) = y_i . F. Rows and columns are indexed by age.
struct Memory {
  std::vector<std::vector<float>> s, y;  // slot storage
  std::vector<std::size_t> slot;         // slot of each stored pair, oldest first
  std::array<std::array<double, max_memory>, max_memory> r{}, yy{};
  std::array<double, max_memory> fs{}, fy{};

  std::size_t count() const { return slot.size(); }
  std::size_t free_slot() const {
    std::size_t k = 0;
    while (std::find(slot.begin(), slot.end(), k) != slot.end()) ++k;
    return k;
  }
  void drop_oldest() {
    const std::size_t c = count();
    for (std::size_t i = 0; i + 1 < c; ++i) {
      for (std::size_t j = 0; j + 1 < c; ++j) {
        r[i][j] = r[i + 1][j + 1];
        yy[i][j] = yy[i + 1][j + 1];
      }
      fs[i] = fs[i + 1];
      fy[i] = fy[i + 1];
    }
    slot.erase(slot.begin());
  }
};

// The direction d = H F as coefficients on the stored s_i, y_i and F, by the compact form of
// Byrd, Nocedal and Schnabel (Math. Prog. 63, 129 (1994), eq. 2.6) with H_0 = gamma I:
//   u = R^-1 S^T F,   d = gamma F + S R^-T ((D + gamma Y^T Y) u - gamma Y^T F) - gamma Y u.
struct Direction {
  std::array<double, max_memory> on_s{}, on_y{};
  double on_f = 1;
};

Direction compact_direction(const Memory& mem, double gamma) {
  const std::size_t c = mem.count();
  Direction q;
  q.on_f = gamma;
  std::array<double, max_memory> u{}, v{};
  for (std::size_t i = c; i-- > 0;) {  // R u = S^T F, R upper triangular
    double t = mem.fs[i];
    for (std::size_t j = i + 1; j < c; ++j) t -= mem.r[i][j] * u[j];
    u[i] = t / mem.r[i][i];
  }
  for (std::size_t i = 0; i < c; ++i) {  // v = (D + gamma Y^T Y) u - gamma Y^T F
    double t = mem.r[i][i] * u[i] - gamma * mem.fy[i];
    for (std::size_t j = 0; j < c; ++j) t += gamma * mem.yy[i][j] * u[j];
    v[i] = t;
  }
  for (std::size_t i = 0; i < c; ++i) {  // R^T w = v, R^T lower triangular
    double t = v[i];
    for (std::size_t j = 0; j < i; ++j) t -= mem.r[j][i] * q.on_s[j];
    q.on_s[i] = t / mem.r[i][i];
    q.on_y[i] = -gamma * u[i];
  }
  return q;
}

}  // namespace

LbfgsResult descend_lbfgs(Packing& p, NeighbourList& nlist, const ContactLaw& law, std::span<double> forces,
                          const LbfgsStop& stop, const LbfgsParams& params, std::span<const double> external) {
  params.validate();
  const std::size_t n = p.size(), dim = 3 * n, m = params.memory;
  const PeriodicBox box = p.box;
  LbfgsResult out;
  struct Entry {
    double max_f2 = 0, ff = 0;  // max_i |F_i|^2 and sum_i |F_i|^2 (a NaN shows in the sum)
  };
  const Entry entry = reduce_particles(
      n, Entry{},
      [&](std::size_t i, Entry& a) {
        const Vec3 fi = load3(forces, i);
        a.max_f2 = std::max(a.max_f2, dot(fi, fi));
        a.ff += dot(fi, fi);
      },
      [](Entry& a, const Entry& b) {
        a.max_f2 = std::max(a.max_f2, b.max_f2);
        a.ff += b.ff;
      });
  out.max_force = std::sqrt(entry.max_f2);
  if (!std::isfinite(entry.ff)) {
    out.status = LbfgsStatus::non_finite;
    return out;
  }
  if (out.max_force < stop.target) {
    out.status = LbfgsStatus::reached;
    return out;
  }

  Memory mem;
  mem.s.assign(m, std::vector<float>(dim));
  mem.y.assign(m, std::vector<float>(dim));
  std::vector<double> direction(dim), previous(dim);
  std::span<double> f = forces, f_old = previous;
  double* const d = direction.data();
  // H_0 = gamma I: 1/k before the first pair (a steepest-descent step, cut to max_move), then
  // s.y / y.y of the newest pair (the usual scaling).
  double gamma = 1.0 / law_stiffness(law);
  auto finish = [&](LbfgsStatus status) {
    if (f.data() != forces.data()) std::copy(f.begin(), f.end(), forces.begin());
    out.status = status;
    return out;
  };

  constexpr double rounding_allowance = 1e-12;  // ulps of x + s, as FIRE's drift bound
  double drift_bound = 0;
  auto check_list = [&] {
    if (drift_bound <= 0.5 * nlist.skin()) return;
    const double exact2 = nlist.max_displacement_squared(p);
    drift_bound = nlist.update(p, exact2) ? 0.0 : std::sqrt(exact2);
  };

  // x += scale d, folded into the box: the fold of a chunk's coordinates runs only if one left.
  auto advance = [&](std::size_t c0, std::size_t c1, double scale) {
    double* __restrict x = p.positions.data();
    int outside = 0;
    for (std::size_t e = c0; e < c1; ++e) {
      const double xe = x[e] + scale * d[e];
      x[e] = xe;
      outside |= (xe < 0) | (xe >= box.L);
    }
    if (outside)
      for (std::size_t e = c0; e < c1; ++e) x[e] = fold_into_box(box, x[e]);
  };
  auto move = [&](double scale) {
    reduce_particle_ranges(
        n, 0, [&](std::size_t begin, std::size_t end, int&) { advance(3 * begin, 3 * end, scale); },
        [](int&, int) {});
  };
  // d = on_f F + sum_k (on_s_k s_k + on_y_k y_k), each element summed in that order, and the
  // full step x += d taken in the same pass (most steps are not cut to max_move, and a cut
  // or a rejection moves again); returns F . d and max_i |d_i|^2.
  struct DirectionSums {
    double fd = 0, max_d2 = 0;
  };
  auto step_along_direction = [&](const Direction& q) {
    const std::size_t c = mem.count();
    const double* fp = f.data();
    return reduce_particle_ranges(
        n, DirectionSums{},
        [&](std::size_t begin, std::size_t end, DirectionSums& acc) {
          const std::size_t c0 = 3 * begin, c1 = 3 * end;
          for (std::size_t e = c0; e < c1; ++e) d[e] = q.on_f * fp[e];
          for (std::size_t k = 0; k < c; ++k) {
            const float* sk = mem.s[mem.slot[k]].data();
            const float* yk = mem.y[mem.slot[k]].data();
            const double a = q.on_s[k], b = q.on_y[k];
            for (std::size_t e = c0; e < c1; ++e)
              d[e] += a * static_cast<double>(sk[e]) + b * static_cast<double>(yk[e]);
          }
          acc.fd += dot2_range(fp + c0, fp + c0, d + c0, c1 - c0).first;
          for (std::size_t e = c0; e < c1; e += 3)
            acc.max_d2 = std::max(acc.max_d2, d[e] * d[e] + d[e + 1] * d[e + 1] + d[e + 2] * d[e + 2]);
          advance(c0, c1, 1.0);
        },
        [](DirectionSums& a, const DirectionSums& b) {
          a.fd += b.fd;
          a.max_d2 = std::max(a.max_d2, b.max_d2);
        });
  };

  // Stagnation (LbfgsStop::stagnation_window): the lowest max|F| at the window's start.
  double lowest = out.max_force, window_lowest = out.max_force;
  std::size_t window_start = 0;
  while (out.iterations < stop.max_steps) {
    if (cancel_requested(stop.cancel)) return finish(LbfgsStatus::cancelled);
    if (stop.stagnation_window && out.iterations - window_start >= stop.stagnation_window) {
      if (!(lowest < 0.5 * window_lowest)) return finish(LbfgsStatus::stalled);
      window_lowest = lowest;
      window_start = out.iterations;
    }
    DirectionSums ds = step_along_direction(compact_direction(mem, gamma));
    if (!(ds.fd > 0) && mem.count() > 0) {
      // Not a descent direction (curvature pairs from a region the step has left): back, and
      // the memory afresh from F itself.
      move(-1.0);
      mem.slot.clear();
      ++out.resets;
      ds = step_along_direction(compact_direction(mem, gamma));
    }
    if (!std::isfinite(ds.fd) || !std::isfinite(ds.max_d2)) return finish(LbfgsStatus::non_finite);
    if (!(ds.fd > 0)) {  // F vanishes to round-off above target: nothing to descend on
      move(-1.0);
      return finish(LbfgsStatus::stalled);
    }

    // The step s = t d, t = min(1, max_move / max|d|), cut back while the trapezoid Armijo
    // test fails: -(F_old + F_new) . s / 2 <= -armijo F_old . s.
    double t = std::min(1.0, params.max_move / std::sqrt(ds.max_d2));
    if (t < 1) {  // x + d went too far: back to x + t d (the list serves only x + t d)
      move(t - 1);
      ++out.capped;
    }
    std::swap(f, f_old);  // F at the start of the step is now f_old
    drift_bound += t * std::sqrt(ds.max_d2) + rounding_allowance;
    std::size_t cuts = 0;
    ForcePowers pw;
    for (;;) {
      check_list();
      pw = compute_forces_and_powers(p, nlist, law, f, direction, external);  // fv = F_new . d
      ++out.force_evals;
      if (!std::isfinite(pw.ff) || !std::isfinite(pw.fv)) return finish(LbfgsStatus::non_finite);
      if (pw.fv >= -(1 - 2 * armijo) * ds.fd) break;
      if (++cuts > params.max_backtracks) {
        move(-t);  // back to the last accepted state, to round-off
        drift_bound += t * std::sqrt(ds.max_d2) + rounding_allowance;
        check_list();
        out.max_force = compute_forces_only(p, nlist, law, f, external);
        ++out.force_evals;
        return finish(LbfgsStatus::stalled);
      }
      // To the minimum of the quadratic with slopes -F_old.d at 0 and -F_new.d at t.
      const double cut = std::clamp(ds.fd / (ds.fd - pw.fv), 0.1, 0.5);
      move((cut - 1) * t);
      drift_bound += (1 - cut) * t * std::sqrt(ds.max_d2) + rounding_allowance;
      t *= cut;
      ++out.backtracks;
    }
    ++out.iterations;
    out.max_force = pw.max_force;
    lowest = std::min(lowest, out.max_force);
    if (out.max_force < stop.target) return finish(LbfgsStatus::reached);

    // The new pair s = t d, y = F_old - F_new (the change of grad U), stored in float into a
    // free slot (the oldest, once the ring is full), and in the same pass every dot product
    // the next direction needs, from the stored values: s_j.y_new and y_j.y_new for the new
    // column of R and Y^T Y, s_j.F and y_j.F for the new F (j over the kept pairs and the new).
    if (mem.count() == m) mem.drop_oldest();
    const std::size_t c = mem.count(), slot = mem.free_slot();
    float* const s_new = mem.s[slot].data();
    float* const y_new = mem.y[slot].data();
    // Sums: [0, c] s_j.y_new, [c+1, 2c+1] y_j.y_new, [2c+2, 3c+2] s_j.F, [3c+3, 4c+3] y_j.F,
    // with j = c the new pair, then s_new.s_new.
    constexpr std::size_t K = 4 * (max_memory + 1) + 1;
    struct PairSums {
      std::array<double, K> v{};
    };
    const double* fo = f_old.data();
    const double* fp = f.data();
    const PairSums sums = reduce_particle_ranges(
        n, PairSums{},
        [&](std::size_t begin, std::size_t end, PairSums& acc) {
          const std::size_t c0 = 3 * begin, len = 3 * (end - begin);
          double yd[3 * particle_grain];  // y_new as stored, widened back
          for (std::size_t e = 0; e < len; ++e) {
            s_new[c0 + e] = static_cast<float>(t * d[c0 + e]);
            y_new[c0 + e] = static_cast<float>(fo[c0 + e] - fp[c0 + e]);
            yd[e] = static_cast<double>(y_new[c0 + e]);
          }
          for (std::size_t j = 0; j <= c; ++j) {
            const float* sj = j < c ? mem.s[mem.slot[j]].data() + c0 : s_new + c0;
            const float* yj = j < c ? mem.y[mem.slot[j]].data() + c0 : y_new + c0;
            const auto [ys, fs] = dot2_range(yd, fp + c0, sj, len);
            const auto [yy, fy] = dot2_range(yd, fp + c0, yj, len);
            acc.v[j] += ys;
            acc.v[c + 1 + j] += yy;
            acc.v[2 * c + 2 + j] += fs;
            acc.v[3 * c + 3 + j] += fy;
          }
          double sd[3 * particle_grain];
          for (std::size_t e = 0; e < len; ++e) sd[e] = static_cast<double>(s_new[c0 + e]);
          acc.v[4 * c + 4] += dot2_range(sd, sd, s_new + c0, len).first;
        },
        [](PairSums& a, const PairSums& b) {
          for (std::size_t k = 0; k < K; ++k) a.v[k] += b.v[k];
        });
    const auto& v = sums.v;
    for (std::size_t j = 0; j < c; ++j) {
      mem.fs[j] = v[2 * c + 2 + j];
      mem.fy[j] = v[3 * c + 3 + j];
    }
    const double sy = v[c], yy = v[2 * c + 1], ss = v[4 * c + 4];
    if (sy > curvature_floor * std::sqrt(ss * yy)) {
      for (std::size_t j = 0; j < c; ++j) {
        mem.r[j][c] = v[j];
        mem.yy[j][c] = mem.yy[c][j] = v[c + 1 + j];
      }
      mem.r[c][c] = sy;
      mem.yy[c][c] = yy;
      mem.fs[c] = v[3 * c + 2];
      mem.fy[c] = v[4 * c + 3];
      mem.slot.push_back(slot);
      gamma = sy / yy;
    }
  }
  return finish(LbfgsStatus::max_steps);
}

}  // namespace gp
