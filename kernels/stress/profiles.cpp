#include "kernels/stress/profiles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "kernels/core/format.hpp"

namespace gp {
namespace {

void require_map(const StressMap& map) {
  if (!(map.pixel > 0)) throw std::invalid_argument("map pixel " + format_number(map.pixel) + " must be positive");
  if (map.value.size() != map.nu * map.nv || map.weight.size() != map.nu * map.nv)
    throw std::invalid_argument("map value/weight sizes do not match nu x nv = " + std::to_string(map.nu) +
                                " x " + std::to_string(map.nv));
}

// Pools pixel k into profile point `point`: sum W v and sum W; empty pixels carry nothing.
void pool(const StressMap& map, std::size_t k, std::size_t point, std::vector<double>& sum_wv,
          std::vector<double>& sum_w) {
  if (!(map.weight[k] > 0)) return;
  sum_wv[point] += map.weight[k] * map.value[k];
  sum_w[point] += map.weight[k];
}

Profile1D finish(std::vector<double> x, const std::vector<double>& sum_wv, std::vector<double> sum_w) {
  Profile1D p;
  p.value.resize(x.size());
  for (std::size_t k = 0; k < x.size(); ++k)
    p.value[k] = sum_w[k] > 0 ? sum_wv[k] / sum_w[k] : std::numeric_limits<double>::quiet_NaN();
  p.x = std::move(x);
  p.weight = std::move(sum_w);
  return p;
}

}  // namespace

Profile1D central_cut(const StressMap& map, double strip) {
  require_map(map);
  if (!(strip > 0)) throw std::invalid_argument("strip " + format_number(strip) + " must be positive");
  std::vector<double> x(map.nu), sum_wv(map.nu, 0.0), sum_w(map.nu, 0.0);
  for (std::size_t i = 0; i < map.nu; ++i) x[i] = map.u_centre(i);
  bool any_row = false;
  for (std::size_t j = 0; j < map.nv; ++j) {
    if (!(std::abs(map.v_centre(j)) < strip / 2)) continue;
    any_row = true;
    for (std::size_t i = 0; i < map.nu; ++i) pool(map, j * map.nu + i, i, sum_wv, sum_w);
  }
  if (!any_row) throw std::invalid_argument("strip " + format_number(strip) + " contains no pixel row centre");
  return finish(std::move(x), sum_wv, std::move(sum_w));
}

Profile1D azimuthal_mean(const StressMap& map, double bin) {
  require_map(map);
  if (!(bin > 0)) throw std::invalid_argument("bin " + format_number(bin) + " must be positive");
  const double inscribed = std::min({-map.u_min(), map.u_max(), -map.v_min(), map.v_max()});
  const double rings_real = std::floor(inscribed / bin);
  if (!(rings_real >= 1))
    throw std::invalid_argument("bin " + format_number(bin) + " exceeds the map's inscribed radius " + format_number(inscribed));
  const auto rings = static_cast<std::size_t>(rings_real);
  std::vector<double> x(rings), sum_wv(rings, 0.0), sum_w(rings, 0.0);
  for (std::size_t k = 0; k < rings; ++k) x[k] = (static_cast<double>(k) + 0.5) * bin;
  for (std::size_t j = 0; j < map.nv; ++j)
    for (std::size_t i = 0; i < map.nu; ++i) {
      const double r = std::hypot(map.u_centre(i), map.v_centre(j));
      const auto ring = static_cast<std::size_t>(std::floor(r / bin));
      if (ring < rings) pool(map, j * map.nu + i, ring, sum_wv, sum_w);
    }
  return finish(std::move(x), sum_wv, std::move(sum_w));
}

void rescale(Profile1D& profile, double h, double F) {
  if (!(std::isfinite(h) && h > 0)) throw std::invalid_argument("depth h " + format_number(h) + " must be positive");
  if (!(std::isfinite(F) && F > 0))
    throw std::invalid_argument("source force F " + format_number(F) + " must be positive");
  const double factor = h * h / F;
  for (double& v : profile.value) v *= factor;
}

}  // namespace gp
