#include "analysis/dipole_continuum.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "analysis/error.hpp"
#include "kernels/core/parallel.hpp"

namespace gp::analysis {

namespace {

void check_points(const std::vector<double>& v, const char* what) {
  if (v.size() % 3 != 0) throw AnalysisError(std::string("dipole continuum: ") + what + " are not 3 per point");
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw AnalysisError(std::string("dipole continuum: a non-finite ") + what + " (point " + std::to_string(i / 3) + ")");
}

// One reciprocal-lattice vector of the half space (its -k gives the same term: sin and D k
// both change sign), with the weights of U_a and U_b per unit sin(k . r), the factor 2 of the
// pair and 1/V included.
struct Mode {
  int m[3];
  double transverse[3], longitudinal[3];
};

// The half space: m_x > 0, or m_x = 0 and m_y > 0, or m_x = m_y = 0 and m_z > 0; |m| <= m_max.
// Ordered by (m_x, m_y, m_z), so that the (m_x, m_y) phase changes only between columns.
std::vector<Mode> half_space_modes(const Dipole& d, double box, const ContinuumSpread& spread) {
  const double k_unit = 2 * std::numbers::pi / box;
  const double k_max = spread.cutoff / spread.width;
  const int m_max = static_cast<int>(std::floor(k_max / k_unit));
  const double volume = box * box * box;
  std::vector<Mode> modes;
  for (int mx = 0; mx <= m_max; ++mx)
    for (int my = -m_max; my <= m_max; ++my)
      for (int mz = -m_max; mz <= m_max; ++mz) {
        if (mx == 0 && (my < 0 || (my == 0 && mz <= 0))) continue;
        const double k[3] = {k_unit * mx, k_unit * my, k_unit * mz};
        const double k2 = k[0] * k[0] + k[1] * k[1] + k[2] * k[2];
        if (k2 > k_max * k_max) continue;
        const double s = 0.5 * k2 * spread.width * spread.width;
        const double weight = 2.0 / volume * std::exp(-s) * (1 + s) / k2;
        double dk[3];
        for (int a = 0; a < 3; ++a) dk[a] = d[3 * a] * k[0] + d[3 * a + 1] * k[1] + d[3 * a + 2] * k[2];
        const double along = (k[0] * dk[0] + k[1] * dk[1] + k[2] * dk[2]) / k2;  // k^ . D k / |k|
        Mode mode{{mx, my, mz}, {}, {}};
        for (int a = 0; a < 3; ++a) {
          mode.longitudinal[a] = weight * along * k[a];
          mode.transverse[a] = weight * dk[a] - mode.longitudinal[a];
        }
        modes.push_back(mode);
      }
  return modes;
}

}  // namespace

Dipole force_dipole(const std::vector<double>& offset, const std::vector<double>& load) {
  if (offset.size() != load.size()) throw AnalysisError("force dipole: offsets and loads differ in size");
  check_points(offset, "offsets");
  check_points(load, "loads");
  Dipole d{};
  for (std::size_t i = 0; i < offset.size(); i += 3)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) d[3 * a + b] += load[i + a] * offset[i + b];
  return d;
}

DipoleField periodic_dipole_field(const std::vector<double>& offset, const Dipole& d, double box,
                                  const ContinuumSpread& spread) {
  check_points(offset, "offsets");
  for (double v : d)
    if (!std::isfinite(v)) throw AnalysisError("dipole continuum: a non-finite force dipole");
  if (!(box > 0 && std::isfinite(box))) throw AnalysisError("dipole continuum: the box side must be > 0");
  if (!(spread.width > 0 && spread.cutoff > 0 && std::isfinite(spread.width) && std::isfinite(spread.cutoff)))
    throw AnalysisError("dipole continuum: the spread's width and cutoff must be > 0");
  const std::vector<Mode> modes = half_space_modes(d, box, spread);
  const std::size_t n = offset.size() / 3;
  int m_max = 0;
  for (const Mode& m : modes) m_max = std::max(m_max, m.m[0]);
  for (const Mode& m : modes) m_max = std::max({m_max, std::abs(m.m[1]), std::abs(m.m[2])});
  DipoleField out;
  out.modes = modes.size();
  out.transverse.assign(3 * n, 0.0);
  out.longitudinal.assign(3 * n, 0.0);
  const double k_unit = 2 * std::numbers::pi / box;
  const std::size_t span = static_cast<std::size_t>(2 * m_max + 1);
  for_each_particle(n, [&](std::size_t i) {
    // exp(i k_unit m x_c) for m in [-m_max, m_max], per axis c.
    std::vector<std::complex<double>> phase(3 * span);
    for (int c = 0; c < 3; ++c)
      for (int m = -m_max; m <= m_max; ++m)
        phase[c * span + static_cast<std::size_t>(m + m_max)] = std::polar(1.0, k_unit * m * offset[3 * i + c]);
    auto at = [&](int c, int m) { return phase[c * span + static_cast<std::size_t>(m + m_max)]; };
    double ua[3] = {0, 0, 0}, ub[3] = {0, 0, 0};
    int column_x = -1, column_y = 0;
    std::complex<double> xy;
    for (const Mode& m : modes) {
      if (m.m[0] != column_x || m.m[1] != column_y) {
        column_x = m.m[0];
        column_y = m.m[1];
        xy = at(0, column_x) * at(1, column_y);
      }
      const std::complex<double> z = at(2, m.m[2]);
      const double s = xy.imag() * z.real() + xy.real() * z.imag();  // sin(k . r)
      for (int a = 0; a < 3; ++a) {
        ua[a] += m.transverse[a] * s;
        ub[a] += m.longitudinal[a] * s;
      }
    }
    for (int a = 0; a < 3; ++a) {
      out.transverse[3 * i + a] = ua[a];
      out.longitudinal[3 * i + a] = ub[a];
    }
  });
  return out;
}

void subtract_mean(std::vector<double>& field) {
  if (field.empty() || field.size() % 3 != 0) throw AnalysisError("subtract mean: a field of no points, or not 3 per point");
  const double n = static_cast<double>(field.size() / 3);
  for (int a = 0; a < 3; ++a) {
    double sum = 0;
    for (std::size_t i = static_cast<std::size_t>(a); i < field.size(); i += 3) sum += field[i];
    for (std::size_t i = static_cast<std::size_t>(a); i < field.size(); i += 3) field[i] -= sum / n;
  }
}

}  // namespace gp::analysis
