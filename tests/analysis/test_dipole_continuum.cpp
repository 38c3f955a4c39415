// The periodic continuum field of a force dipole (dipole_continuum.hpp) against independent
// truths: the infinite medium's Kelvin dipole field near the source (the box's correction
// measured), the Navier equation by finite differences away from the source, periodicity and
// zero mean over the box, convergence in the k cut-off, and the same bits on 1 and 2 threads.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "analysis/dipole_continuum.hpp"
#include "analysis/error.hpp"

namespace gp::analysis {
namespace {

constexpr double shear = 1.3, poisson = 0.28;  // any isotropic medium
constexpr double lambda = 2 * shear * poisson / (1 - 2 * poisson);
constexpr double a_true = 1 / shear, b_true = 1 / (lambda + 2 * shear);

// A general symmetric dipole with a trace (a one-particle source's is of this kind).
const Dipole general = {0.9, 0.35, -0.2, 0.35, -0.4, 0.5, -0.2, 0.5, 0.25};

// u of the moduli above at one point.
std::array<double, 3> field_at(const Dipole& d, double box, const ContinuumSpread& spread, const double* x, double a = a_true,
                               double b = b_true) {
  const DipoleField f = periodic_dipole_field({x[0], x[1], x[2]}, d, box, spread);
  return {a * f.transverse[0] + b * f.longitudinal[0], a * f.transverse[1] + b * f.longitudinal[1],
          a * f.transverse[2] + b * f.longitudinal[2]};
}

// The infinite medium's field of a point dipole, written from the Kelvin solution alone.
std::array<double, 3> kelvin(const Dipole& d, const double* x) {
  const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  const double n[3] = {x[0] / r, x[1] / r, x[2] / r};
  double dn[3], ndn = 0;
  for (int a = 0; a < 3; ++a) {
    dn[a] = d[3 * a] * n[0] + d[3 * a + 1] * n[1] + d[3 * a + 2] * n[2];
    ndn += n[a] * dn[a];
  }
  const double trace = d[0] + d[4] + d[8];
  const double scale = 1 / (16 * std::numbers::pi * shear * (1 - poisson) * r * r);
  std::array<double, 3> u;
  for (int a = 0; a < 3; ++a) u[a] = scale * ((2 - 4 * poisson) * dn[a] - trace * n[a] + 3 * ndn * n[a]);
  return u;
}

double norm(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

TEST(ForceDipole, PairForcesGiveTheirMomentWhereverTheOriginIs) {
  // +f n on a particle at p + s n / 2 and -f n at p - s n / 2: D = f s n n^T for any p.
  const double n[3] = {0.6, 0.0, 0.8}, f = 0.7, s = 1.1;
  for (double shift : {0.0, 2.5}) {
    const double p[3] = {shift, -shift, 0.5 * shift};
    std::vector<double> offset, load;
    for (double sign : {1.0, -1.0})
      for (int a = 0; a < 3; ++a) {
        offset.push_back(p[a] + sign * 0.5 * s * n[a]);
        load.push_back(sign * f * n[a]);
      }
    const Dipole d = force_dipole(offset, load);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) EXPECT_NEAR(d[3 * a + b], f * s * n[a] * n[b], 1e-15) << a << b;
  }
  EXPECT_THROW(force_dipole({0, 0, 0}, {1, 0}), AnalysisError);
  EXPECT_THROW(force_dipole({0, 0, NAN}, {1, 0, 0}), AnalysisError);
}

TEST(DipoleContinuum, IsotropicDipoleIsTheCentreOfDilatation) {
  // D = D0 I: u = (1 - 2 nu) D0 r^ / (8 pi G (1 - nu) r^2), near the source in a large box.
  const double d0 = 0.8;
  const Dipole d = {d0, 0, 0, 0, d0, 0, 0, 0, d0};
  const double x[3] = {1.2, -0.9, 1.1};
  const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  const double box = 20;
  const auto u = field_at(d, box, {0.25, 6}, x);
  const double kelvin = (1 - 2 * poisson) * d0 / (8 * std::numbers::pi * shear * (1 - poisson) * r * r);
  // The fixed box: div u = b D0 (delta - 1/V), the compensating uniform compression adds
  // -b D0 r / (3 V), a relative -4 pi r^3 / (3 L^3) (3.6e-3 here); the cubic lattice's images
  // add nothing at this order (their strain at the source is traceless and cubic: zero).
  const double expected = kelvin * (1 - 4 * std::numbers::pi * r * r * r / (3 * box * box * box));
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(u[a], expected * x[a] / r, 2e-4 * kelvin) << a;
  // The box's term is resolved: without it the difference is ten times the tolerance.
  EXPECT_GT(norm({u[0] - kelvin * x[0] / r, u[1] - kelvin * x[1] / r, u[2] - kelvin * x[2] / r}), 2e-3 * kelvin);
}

TEST(DipoleContinuum, GeneralDipoleIsKelvinPlusAHomogeneousStrainOfTheBox) {
  // The periodic field minus the infinite medium's is the images' and the fixed box's (no net
  // strain): smooth and odd about the source, so a homogeneous strain E x to O((r / L)^5).
  // Relative to Kelvin's D / (G r^2) it grows as (r / L)^3: measured here at r = 1.5 to 3 d in
  // boxes of 14 and 20 d, with the strain fitted and removed.
  const ContinuumSpread spread{0.25, 6};
  auto check = [&](double box, double worst_expected_at_3) {
    std::vector<double> worst;  // max |u - u_K| / |u_K| per distance
    Eigen::MatrixXd design(0, 9);
    Eigen::VectorXd rhs(0);
    std::vector<std::array<double, 3>> points, kelvins;
    std::vector<std::array<double, 3>> deltas;
    for (double r : {1.5, 2.0, 2.5, 3.0}) {
      std::mt19937_64 rng(1);
      std::uniform_real_distribution<double> cube(-1, 1);
      std::vector<double> xs;
      while (xs.size() < 3 * 12) {
        double x[3] = {cube(rng), cube(rng), cube(rng)};
        const double len = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        if (len < 0.1 || len > 1) continue;
        for (double c : x) xs.push_back(c * r / len);
      }
      const DipoleField f = periodic_dipole_field(xs, general, box, spread);
      double w = 0;
      for (std::size_t i = 0; i < xs.size(); i += 3) {
        const auto k_u = kelvin(general, &xs[i]);
        std::array<double, 3> delta;
        for (int a = 0; a < 3; ++a) delta[a] = a_true * f.transverse[i + a] + b_true * f.longitudinal[i + a] - k_u[a];
        w = std::max(w, norm(delta) / norm(k_u));
        points.push_back({xs[i], xs[i + 1], xs[i + 2]});
        kelvins.push_back(k_u);
        deltas.push_back(delta);
      }
      worst.push_back(w);
    }
    // delta_a = E_ab x_b by least squares over every point.
    const auto m = static_cast<Eigen::Index>(3 * points.size());
    design = Eigen::MatrixXd::Zero(m, 9);
    rhs.resize(m);
    for (std::size_t p = 0; p < points.size(); ++p)
      for (int a = 0; a < 3; ++a) {
        const auto row = static_cast<Eigen::Index>(3 * p + static_cast<std::size_t>(a));
        for (int b = 0; b < 3; ++b) design(row, 3 * a + b) = points[p][b];
        rhs(row) = deltas[p][a];
      }
    const Eigen::VectorXd strain = design.colPivHouseholderQr().solve(rhs);
    const Eigen::VectorXd rest = rhs - design * strain;
    double worst_rest = 0;
    for (std::size_t p = 0; p < points.size(); ++p)
      worst_rest = std::max(worst_rest, std::sqrt(rest.segment(static_cast<Eigen::Index>(3 * p), 3).squaredNorm()) / norm(kelvins[p]));
    std::printf("L = %g: max |u - u_Kelvin| / |u_Kelvin| at r = 1.5, 2, 2.5, 3: %.2e %.2e %.2e %.2e; after the strain: %.2e\n",
                box, worst[0], worst[1], worst[2], worst[3], worst_rest);
    // The box's strain is resolved, it grows as r^3 (a factor 8 from 1.5 to 3 d, within 25 %) ...
    EXPECT_GT(worst[3], 0.5 * worst_expected_at_3);
    EXPECT_LT(worst[3], 2.0 * worst_expected_at_3);
    EXPECT_NEAR(worst[3] / worst[0], 8.0, 2.0);
    // ... and it is all there is: what remains is (r / L)^2 smaller.
    EXPECT_LT(worst_rest, 3.0 * worst[3] * std::pow(3.0 / box, 2));
    return worst[3];
  };
  // ~20 (r / L)^3 (measured: 6.5e-2 at r = 3 d, L = 20 d), so ~30 % at L/4: the periodic field,
  // not Kelvin's, is the continuum's response in the box.
  const double at20 = check(20, 20 * std::pow(3.0 / 20, 3));
  const double at14 = check(14, 20 * std::pow(3.0 / 14, 3));
  EXPECT_NEAR(at14 / at20, std::pow(20.0 / 14, 3), 0.2 * std::pow(20.0 / 14, 3));
}

TEST(DipoleContinuum, SatisfiesTheNavierEquationAwayFromTheSource) {
  // G lap u + (lambda + G) grad div u = 0 by central differences (step h) at points a few w
  // from the source and from its images; the residual is compared with the size of G lap u.
  const double box = 10, h = 1e-3;
  // Cut-off 8: the truncated spread rings at e^{-32} of its peak, far below the far field's
  // Laplacian (the second differences weigh the highest modes by k^2).
  const ContinuumSpread spread{0.3, 8};
  // The operator of the true moduli on the field a U_a + b U_b.
  auto navier = [&](const double* x, double a, double b, double& residual, double& scale) {
    // The stencil: x, x +- 2h e_p, x +- h e_p +- h e_q (p < q), in one call.
    std::vector<double> pts;
    auto add = [&](int p, double sp, int q, double sq) {
      double y[3] = {x[0], x[1], x[2]};
      if (p >= 0) y[p] += sp * h;
      if (q >= 0) y[q] += sq * h;
      pts.insert(pts.end(), {y[0], y[1], y[2]});
    };
    add(-1, 0, -1, 0);
    for (int p = 0; p < 3; ++p)
      for (int q = p; q < 3; ++q)
        for (double sp : {1.0, -1.0})
          for (double sq : {1.0, -1.0}) add(p, sp, q, sq);
    const DipoleField f = periodic_dipole_field(pts, general, box, spread);
    auto u = [&](std::size_t k, int c) { return a * f.transverse[3 * k + c] + b * f.longitudinal[3 * k + c]; };
    // hess[c][p][q] = d_p d_q u_c
    double hess[3][3][3];
    std::size_t k = 1;
    for (int p = 0; p < 3; ++p)
      for (int q = p; q < 3; ++q, k += 4)
        for (int c = 0; c < 3; ++c) {
          // k: (+,+), (+,-), (-,+), (-,-); for p = q the first and last are +-2h along p.
          const double v = p == q ? (u(k, c) - 2 * u(0, c) + u(k + 3, c)) / (4 * h * h)
                                  : (u(k, c) - u(k + 1, c) - u(k + 2, c) + u(k + 3, c)) / (4 * h * h);
          hess[c][p][q] = hess[c][q][p] = v;
        }
    residual = scale = 0;
    for (int c = 0; c < 3; ++c) {
      const double lap = shear * (hess[c][0][0] + hess[c][1][1] + hess[c][2][2]);
      const double grad_div = (lambda + shear) * (hess[0][c][0] + hess[1][c][1] + hess[2][c][2]);
      residual += (lap + grad_div) * (lap + grad_div);
      scale += lap * lap + grad_div * grad_div;
    }
    residual = std::sqrt(residual);
    scale = std::sqrt(scale);
  };
  const double points[4][3] = {{1.7, 0.4, -0.9}, {-2.5, 1.5, 0.3}, {0.2, -3.1, 2.2}, {4.0, 3.5, -4.2}};
  for (const auto& x : points) {
    double residual, scale;
    navier(x, a_true, b_true, residual, scale);
    EXPECT_LT(residual, 1e-4 * scale) << x[0] << ' ' << x[1] << ' ' << x[2];
    // The equation tests the pairing of the two fields: U_b with the wrong weight fails it.
    navier(x, a_true, 2 * b_true, residual, scale);
    EXPECT_GT(residual, 0.05 * scale);
  }
}

TEST(DipoleContinuum, PeriodicWithZeroMeanOverTheBox) {
  const double box = 7.5;
  const ContinuumSpread spread{0.6, 6};
  // Periodic: the same field at x and at x + L m.
  const double x[3] = {1.1, -2.3, 0.7};
  const double shifted[3] = {x[0] + box, x[1] - 2 * box, x[2] + box};
  const auto u = field_at(general, box, spread, x), v = field_at(general, box, spread, shifted);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(u[a], v[a], 1e-12 * norm(u));
  // Zero mean: on a regular grid finer than the shortest wavelength kept, every mode sums to 0.
  const int n = 24;  // > 2 m_max = 2 floor(6 / 0.6 / (2 pi / 7.5)) = 22
  std::vector<double> grid;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) grid.insert(grid.end(), {box * (i + 0.3) / n, box * (j + 0.6) / n, box * (k + 0.1) / n});
  const DipoleField f = periodic_dipole_field(grid, general, box, spread);
  double mean[3] = {0, 0, 0}, rms = 0;
  for (std::size_t i = 0; i < f.transverse.size(); ++i) {
    mean[i % 3] += f.transverse[i] + f.longitudinal[i];
    rms += (f.transverse[i] + f.longitudinal[i]) * (f.transverse[i] + f.longitudinal[i]);
  }
  const double count = n * n * n;
  rms = std::sqrt(rms / count);
  for (double m : mean) EXPECT_LT(std::abs(m / count), 1e-12 * rms);
  // subtract_mean leaves a zero mean on any points.
  std::vector<double> field = {1, 2, 3, 5, -1, 0, -3, 4, 9};
  subtract_mean(field);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(field[a] + field[a + 3] + field[a + 6], 0, 1e-15);
  EXPECT_THROW(subtract_mean(field = {1, 2}), AnalysisError);
}

TEST(DipoleContinuum, ConvergedInTheCutoff) {
  const double box = 12, x[3] = {2.1, 1.3, -1.7};
  const auto u6 = field_at(general, box, {0.3, 6}, x), u8 = field_at(general, box, {0.3, 8}, x);
  const auto u4 = field_at(general, box, {0.3, 4}, x);
  const double d68 = norm({u6[0] - u8[0], u6[1] - u8[1], u6[2] - u8[2]}) / norm(u8);
  const double d48 = norm({u4[0] - u8[0], u4[1] - u8[1], u4[2] - u8[2]}) / norm(u8);
  EXPECT_LT(d68, 1e-6);
  EXPECT_GT(d48, d68);  // the tail is there to cut: a coarse cut-off shows it
}

TEST(DipoleContinuum, SameBitsOnOneAndTwoThreads) {
  std::vector<double> offset;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> cube(-4, 4);
  for (int i = 0; i < 3 * 700; ++i) offset.push_back(cube(rng));
  DipoleField one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = periodic_dipole_field(offset, general, 8, {0.5, 6});
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = periodic_dipole_field(offset, general, 8, {0.5, 6});
  }
  EXPECT_EQ(one.transverse, two.transverse);
  EXPECT_EQ(one.longitudinal, two.longitudinal);
}

TEST(DipoleContinuum, RefusesBadInput) {
  EXPECT_THROW(periodic_dipole_field({1, 2}, general, 8), AnalysisError);
  EXPECT_THROW(periodic_dipole_field({1, 2, 3}, general, 0), AnalysisError);
  EXPECT_THROW(periodic_dipole_field({1, 2, 3}, general, 8, {0, 6}), AnalysisError);
  EXPECT_THROW(periodic_dipole_field({1, 2, 3}, general, 8, {0.3, 0}), AnalysisError);
  Dipole bad = general;
  bad[4] = NAN;
  EXPECT_THROW(periodic_dipole_field({1, 2, 3}, bad, 8), AnalysisError);
}

}  // namespace
}  // namespace gp::analysis
