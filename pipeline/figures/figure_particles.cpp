#include "figures/figure_particles.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <unordered_map>

#include "io/hdf5_file.hpp"
#include "io/packing_file.hpp"
#include "io/response_file.hpp"

namespace gp::figures::detail {
namespace {

constexpr std::size_t kKept = 3;         // (configuration, run) entries kept for the next figures
constexpr double kSiteRadius = 0.3;      // d: particles this close in the plane share a site
constexpr double kPooledFraction = 0.9;  // of the particles on sites seen by at least half the slabs

double section_radius(double diameter, double offset) {
  const double r = 0.5 * diameter;
  return std::sqrt(std::max(r * r - offset * offset, 0.0));
}

// A particle of one slab in the map's plane.
struct Point {
  double u, v, radius, value;
  std::size_t slab;
};

// The mean per site of points from `slabs` slabs, sites found on a periodic cell grid of the
// plane (period L along u, and along v when periodic_v); empty when the points do not sit on
// shared sites.
std::vector<render::Disc> pool_sites(const std::vector<Point>& points, std::size_t slabs, double L, bool periodic_v) {
  struct Site {
    double u0, v0;  // the first member's position
    double du = 0, dv = 0, radius = 0, value = 0;
    std::size_t members = 0, last_slab = static_cast<std::size_t>(-1);
  };
  std::vector<Site> sites;
  const auto wrap = [L](double d) { return d - L * std::floor(d / L + 0.5); };
  // Cells at least a site diameter wide and a whole number of them per period, so that the
  // neighbours of a cell at one edge are those at the other.
  const long n = std::max(3L, static_cast<long>(std::floor(L / (2 * kSiteRadius))));
  const double cell = L / static_cast<double>(n);
  const auto cell_u = [&](double u) { return static_cast<long>(std::floor((u + 0.5 * L) / cell)); };
  const auto cell_v = [&](double v) { return static_cast<long>(std::floor((periodic_v ? v + 0.5 * L : v) / cell)); };
  const auto key = [&](long i, long j) {
    const auto m = [n](long k) { return ((k % n) + n) % n; };
    return static_cast<long long>(m(i)) * (4 * n) + (periodic_v ? m(j) : j + n);
  };
  std::unordered_map<long long, std::vector<std::size_t>> grid;
  for (const Point& p : points) {
    const long ci = cell_u(p.u), cj = cell_v(p.v);
    std::size_t found = sites.size();
    for (long di = -1; di <= 1 && found == sites.size(); ++di)
      for (long dj = -1; dj <= 1 && found == sites.size(); ++dj) {
        const auto it = grid.find(key(ci + di, cj + dj));
        if (it == grid.end()) continue;
        for (std::size_t s : it->second) {
          const double du = wrap(p.u - sites[s].u0), dv = periodic_v ? wrap(p.v - sites[s].v0) : p.v - sites[s].v0;
          if (du * du + dv * dv < kSiteRadius * kSiteRadius && sites[s].last_slab != p.slab) {
            found = s;
            break;
          }
        }
      }
    if (found == sites.size()) {
      sites.push_back({p.u, p.v});
      grid[key(ci, cj)].push_back(found);
    }
    Site& s = sites[found];
    s.du += wrap(p.u - s.u0);
    s.dv += periodic_v ? wrap(p.v - s.v0) : p.v - s.v0;
    s.radius += p.radius;
    s.value += p.value;
    ++s.members;
    s.last_slab = p.slab;
  }
  std::size_t on_shared = 0;
  for (const Site& s : sites)
    if (2 * s.members >= slabs) on_shared += s.members;
  if (static_cast<double>(on_shared) < kPooledFraction * static_cast<double>(points.size())) return {};
  std::vector<render::Disc> out;
  for (const Site& s : sites) {
    const double m = static_cast<double>(s.members);
    out.push_back({s.u0 + s.du / m, s.v0 + s.dv / m, s.radius / m, s.value / m});
  }
  return out;
}

// A disc and its periodic images (period L) that reach into [x0, x1] x [y0, y1].
void add_with_images(std::vector<render::Disc>& out, const render::Disc& d, double L, double x0, double x1, double y0,
                     double y1, bool periodic_y) {
  for (int i = -1; i <= 1; ++i)
    for (int j = periodic_y ? -1 : 0; j <= (periodic_y ? 1 : 0); ++j) {
      const double x = d.x + i * L, y = d.y + j * L;
      if (x + d.radius < x0 || x - d.radius > x1 || y + d.radius < y0 || y - d.radius > y1) continue;
      out.push_back({x, y, d.radius, d.value});
    }
}

// Pooled discs if the points share sites, else those of the first slab only; each with its
// periodic images (period L along u, and along v when periodic_v) that reach into the window
// [-half_width, half_width] x [v0, v1].
SlabDiscs discs_in_window(const std::vector<Point>& points, std::size_t slabs, double L, bool periodic_v,
                          double half_width, double v0, double v1) {
  SlabDiscs picked;
  std::vector<render::Disc> pooled = pool_sites(points, slabs, L, periodic_v);
  if (!pooled.empty()) {
    picked.discs = std::move(pooled);
    picked.pooled = true;
    picked.slabs = slabs;
  } else {
    for (const Point& p : points)
      if (p.slab == 0) picked.discs.push_back({p.u, p.v, p.radius, p.value});
  }
  SlabDiscs out;
  out.pooled = picked.pooled;
  out.slabs = picked.slabs;
  for (const render::Disc& d : picked.discs)
    if (d.radius > 0) add_with_images(out.discs, d, L, -half_width, half_width, v0, v1, periodic_v);
  return out;
}

// The convex polygon (x, y) cut by the half-plane {p : (p - m) . n <= 0}.
void clip(std::vector<double>& x, std::vector<double>& y, double mx, double my, double nx, double ny) {
  std::vector<double> cx, cy;
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const double di = (x[i] - mx) * nx + (y[i] - my) * ny, dj = (x[j] - mx) * nx + (y[j] - my) * ny;
    if (di <= 0) cx.push_back(x[i]), cy.push_back(y[i]);
    if ((di < 0) != (dj < 0) && di != dj) {
      const double t = di / (di - dj);
      cx.push_back(x[i] + t * (x[j] - x[i]));
      cy.push_back(y[i] + t * (y[j] - y[i]));
    }
  }
  x = std::move(cx);
  y = std::move(cy);
}

}  // namespace

std::vector<render::Cell> particle_cells(const std::vector<render::Disc>& discs, double reach) {
  constexpr int kSides = 32;  // of the polygon standing for the circle of reach
  // Neighbours within 2 reach, found on a grid of cells that wide.
  const double cell = 2 * reach;
  const auto key = [cell](double x, double y) {
    return std::pair{static_cast<long>(std::floor(x / cell)), static_cast<long>(std::floor(y / cell))};
  };
  std::map<std::pair<long, long>, std::vector<std::size_t>> grid;
  for (std::size_t i = 0; i < discs.size(); ++i) grid[key(discs[i].x, discs[i].y)].push_back(i);
  std::vector<render::Cell> out;
  out.reserve(discs.size());
  for (std::size_t i = 0; i < discs.size(); ++i) {
    const render::Disc& d = discs[i];
    render::Cell c;
    c.value = d.value;
    for (int k = 0; k < kSides; ++k) {
      // The polygon circumscribes the circle of reach: its sides touch it.
      const double a = 2 * std::numbers::pi * (k + 0.5) / kSides, r = reach / std::cos(std::numbers::pi / kSides);
      c.x.push_back(d.x + r * std::cos(a));
      c.y.push_back(d.y + r * std::sin(a));
    }
    const auto [gi, gj] = key(d.x, d.y);
    for (long di = -1; di <= 1; ++di)
      for (long dj = -1; dj <= 1; ++dj) {
        const auto it = grid.find({gi + di, gj + dj});
        if (it == grid.end()) continue;
        for (std::size_t j : it->second) {
          const double nx = discs[j].x - d.x, ny = discs[j].y - d.y;
          if (j == i || nx * nx + ny * ny >= cell * cell || c.x.size() < 3) continue;
          clip(c.x, c.y, d.x + 0.5 * nx, d.y + 0.5 * ny, nx, ny);  // the half nearer to d
        }
      }
    if (c.x.size() >= 3) out.push_back(std::move(c));
  }
  return out;
}

const std::vector<ParticleSample>& ParticleData::get(const ConfigSummary& c, const std::string& method, double delta_d) {
  const Key key{c.name, method, delta_d};
  for (auto it = recent_.begin(); it != recent_.end(); ++it)
    if (it->first == key) {
      recent_.splice(recent_.begin(), recent_, it);
      return recent_.front().second;
    }
  if (c.response_files.empty() || c.packing_files.size() != c.response_files.size())
    throw NothingToDraw(c.name + ": the results list no response file for each packing (a per-particle map needs both)");
  if (packings_of_ != c.name) {
    packings_of_.clear();  // until every packing of c is read
    packings_.clear();
    for (const std::string& file : c.packing_files) {
      packings_.push_back(io::read_packing_file(run_dir_ / file, {.require_equilibrium = false}).packing);
      ++files_read_;
    }
    packings_of_ = c.name;
  }
  std::vector<ParticleSample> samples;
  for (std::size_t k = 0; k < c.response_files.size(); ++k) {
    const Packing& packing = packings_[k];
    const io::ResponseParticles rs = io::read_response_particles(run_dir_ / c.response_files[k], method, delta_d);
    ++files_read_;
    if (rs.stress.size() != packing.size() || rs.source >= packing.size())
      throw io::FileError(c.response_files[k] + ": " + std::to_string(rs.stress.size()) + " particles, but " +
                          c.packing_files[k] + " has " + std::to_string(packing.size()));
    ParticleSample p;
    p.sample.box = packing.box;
    p.sample.positions = packing.positions;
    p.sample.weights = volume_weights(packing.diameters);
    p.sample.stress = rs.stress;
    p.sample.source = load3(packing.positions, rs.source);
    p.diameters = packing.diameters;
    p.slab = rs.slab;
    p.force = rs.force;
    samples.push_back(std::move(p));
  }
  recent_.emplace_front(key, std::move(samples));
  if (recent_.size() > kKept) recent_.pop_back();
  return recent_.front().second;
}

const PanelCells& ParticleData::face_cells(const ConfigSummary& c, const std::string& method, double delta_d, double h) {
  const PanelKey key{c.name, method, delta_d, false, h};
  if (const auto it = panels_.find(key); it != panels_.end()) return it->second;
  const std::vector<ParticleSample>& s = get(c, method, delta_d);
  const double half = s.front().sample.box.L / 2;
  return panels_[key] = {particle_cells(face_discs(s, h, half).discs), half};
}

const PanelCells& ParticleData::side_cells(const ConfigSummary& c, const std::string& method, double delta_d) {
  const PanelKey key{c.name, method, delta_d, true, 0.0};
  if (const auto it = panels_.find(key); it != panels_.end()) return it->second;
  const std::vector<ParticleSample>& s = get(c, method, delta_d);
  const double half = s.front().sample.box.L / 2;
  return panels_[key] = {particle_cells(side_discs(s, half, half).discs), half};
}

SlabDiscs face_discs(const std::vector<ParticleSample>& samples, double h, double half_width) {
  std::vector<Point> points;
  std::size_t slab = 0;
  // The -z face first: slab 0 is the rendering when the slabs do not pool.
  const Face order[6] = {Face::mz, Face::pz, Face::px, Face::mx, Face::py, Face::my};
  for (const ParticleSample& p : samples)
    for (Face f : order) {
      const double scale = h * h / p.force;
      for (const SlabParticle& q : face_slab(p.sample, f, h, p.slab))
        points.push_back({q.u, q.v, section_radius(p.diameters[q.index], q.offset), q.sigma * scale, slab});
      ++slab;
    }
  return discs_in_window(points, slab, samples.front().sample.box.L, true, half_width, -half_width, half_width);
}

SlabDiscs side_discs(const std::vector<ParticleSample>& samples, double half_width, double depth_max) {
  std::vector<Point> points;
  std::size_t slab = 0;
  const Face order[6] = {Face::mz, Face::pz, Face::px, Face::mx, Face::py, Face::my};
  for (const ParticleSample& p : samples)
    for (Face f : order)
      for (SideAxis axis : {SideAxis::u, SideAxis::v}) {
        for (const SlabParticle& q : side_slab(p.sample, f, axis, p.slab)) {
          if (q.v < 0 || q.v > depth_max) continue;
          points.push_back({q.u, q.v, section_radius(p.diameters[q.index], q.offset), q.sigma * q.v * q.v / p.force,
                            slab});
        }
        ++slab;
      }
  return discs_in_window(points, slab, samples.front().sample.box.L, false, half_width, 0, depth_max);
}

}  // namespace gp::figures::detail
