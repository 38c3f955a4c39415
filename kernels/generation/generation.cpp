#include "kernels/generation/generation.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "kernels/interaction/forces.hpp"
#include "kernels/generation/lattice.hpp"
#include "kernels/neighbours/neighbour_list.hpp"
#include "kernels/core/parallel.hpp"

namespace gp {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("generation " + message);
}

bool finite_nonnegative(double v) { return std::isfinite(v) && v >= 0; }
bool finite_positive(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

void GenerationProtocol::validate() const {
  require(finite_nonnegative(jitter), "jitter = " + num(jitter) + " must be finite and >= 0");
  require(jitter < 1, "jitter = " + num(jitter) + " must be below 1 d");
  require(finite_nonnegative(temperature),
          "temperature = " + num(temperature) + " must be finite and >= 0");
  require(finite_nonnegative(anneal_time),
          "anneal_time = " + num(anneal_time) + " must be finite and >= 0");
  require(finite_nonnegative(damping), "damping = " + num(damping) + " must be finite and >= 0");
  require(finite_positive(md_dt) && md_dt <= 0.2,
          "md_dt = " + num(md_dt) + " must lie in (0, 0.2] sqrt(m/k)");
  require(finite_positive(step_f_tol), "step_f_tol = " + num(step_f_tol) + " must be finite and positive");
  switch (kind) {
    case Kind::plain:
      break;
    case Kind::jitter:
      require(jitter > 0, "kind jitter needs jitter > 0");
      break;
    case Kind::anneal:
      require(anneal_time > 0, "kind anneal needs anneal_time > 0");
      break;
    case Kind::stepwise:
      require(fixed_box || (phi_start > 0 && phi_start < 1),
              "phi_start = " + num(phi_start) + " must lie in (0, 1) for kind stepwise");
      require(finite_positive(phi_step) && phi_step <= 0.1,
              "phi_step = " + num(phi_step) + " must lie in (0, 0.1]");
      break;
  }
}

std::string GenerationProtocol::label() const {
  std::ostringstream s;
  s << to_string(kind);
  if (kind == Kind::stepwise)
    s << (fixed_box ? std::string(" fixed-box") : " phi0=" + num(phi_start)) << " dphi=" << phi_step;
  if (jitter > 0 && kind != Kind::plain) s << " jitter=" << jitter;
  if ((kind == Kind::anneal || kind == Kind::stepwise) && anneal_time > 0)
    s << " T=" << temperature << " t=" << anneal_time << " gamma=" << damping;
  return s.str();
}

GenerationProtocol::Kind parse_generation_kind(const std::string& name) {
  using K = GenerationProtocol::Kind;
  if (name == "plain") return K::plain;
  if (name == "jitter") return K::jitter;
  if (name == "anneal") return K::anneal;
  if (name == "stepwise") return K::stepwise;
  throw std::invalid_argument("generation kind '" + name +
                              "' must be one of plain, jitter, anneal, stepwise");
}

const char* to_string(GenerationProtocol::Kind kind) {
  switch (kind) {
    case GenerationProtocol::Kind::plain: return "plain";
    case GenerationProtocol::Kind::jitter: return "jitter";
    case GenerationProtocol::Kind::anneal: return "anneal";
    case GenerationProtocol::Kind::stepwise: return "stepwise";
  }
  return "?";
}

std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);  // splitmix64
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

void jitter_positions(Packing& p, double amplitude, std::uint64_t seed) {
  if (!(std::isfinite(amplitude) && amplitude >= 0))
    throw std::invalid_argument("jitter amplitude must be finite and >= 0");
  Rng rng(seed);
  for (double& x : p.positions) x = p.box.wrap(x + amplitude * (2.0 * uniform_unit(rng) - 1.0));
}

std::vector<double> thermal_velocities(std::size_t n, double temperature, std::uint64_t seed) {
  if (!(std::isfinite(temperature) && temperature >= 0))
    throw std::invalid_argument("temperature must be finite and >= 0");
  std::vector<double> v(3 * n);
  Rng rng(seed);
  const double sigma = std::sqrt(temperature);  // sqrt(k_B T / m), m = 1
  for (std::size_t c = 0; c < v.size(); c += 2) {
    // Box-Muller: u1 in (0, 1] so the logarithm is finite.
    const double u1 = 1.0 - uniform_unit(rng);
    const double u2 = uniform_unit(rng);
    const double r = sigma * std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    v[c] = r * std::cos(angle);
    if (c + 1 < v.size()) v[c + 1] = r * std::sin(angle);
  }
  if (n == 0) return v;
  struct Momentum {
    double x = 0, y = 0, z = 0;
  };
  const Momentum total = reduce_particles(
      n, Momentum{},
      [&](std::size_t i, Momentum& m) {
        m.x += v[3 * i];
        m.y += v[3 * i + 1];
        m.z += v[3 * i + 2];
      },
      [](Momentum& a, const Momentum& b) {
        a.x += b.x;
        a.y += b.y;
        a.z += b.z;
      });
  const double inv_n = 1.0 / static_cast<double>(n);
  const double mx = total.x * inv_n, my = total.y * inv_n, mz = total.z * inv_n;
  for_each_particle(n, [&](std::size_t i) {
    v[3 * i] -= mx;
    v[3 * i + 1] -= my;
    v[3 * i + 2] -= mz;
  });
  return v;
}

double kinetic_energy(std::span<const double> velocities) {
  return reduce_particles(
      velocities.size() / 3, 0.0,
      [&](std::size_t i, double& acc) {
        for (std::size_t c = 3 * i; c < 3 * i + 3; ++c) acc += 0.5 * velocities[c] * velocities[c];
      },
      [](double& a, const double& b) { a += b; });
}

MdResult damped_md(Packing& p, std::span<double> v, const ContactLaw& law,
                   const MdParams& params) {
  validate(p);
  if (v.size() != p.positions.size())
    throw std::invalid_argument("damped_md: velocities must have 3N components");
  if (!(std::isfinite(params.dt) && params.dt > 0)) throw std::invalid_argument("damped_md: dt must be positive");
  if (!(std::isfinite(params.damping) && params.damping >= 0))
    throw std::invalid_argument("damped_md: damping must be >= 0");
  const double dt = params.dt / std::sqrt(law_stiffness(law));
  const double gamma = params.damping * std::sqrt(law_stiffness(law));
  const std::size_t n = p.size();
  std::vector<double> f(p.positions.size());
  NeighbourList nlist(params.skin);
  nlist.build(p);
  auto keep_in_box = [&](double x) { return (x < 0 || x >= p.box.L) ? p.box.wrap(x) : x; };

  MdResult result;
  double potential = compute_forces(p, nlist, law, f).energy;
  result.kinetic_start = kinetic_energy(v);
  result.potential_start = potential;
  const double e0 = result.kinetic_start + potential;
  const double half = 0.5 * dt;
  const double implicit = 1.0 / (1.0 + 0.5 * gamma * dt);
  for (std::size_t step = 0; step < params.steps; ++step) {
    for_each_particle(n, [&](std::size_t i) {
      for (std::size_t c = 3 * i; c < 3 * i + 3; ++c) {
        v[c] += half * (f[c] - gamma * v[c]);
        p.positions[c] = keep_in_box(p.positions[c] + dt * v[c]);
      }
    });
    nlist.update(p);
    if (params.track_energy)
      potential = compute_forces(p, nlist, law, f).energy;
    else
      compute_forces_only(p, nlist, law, f);
    for_each_particle(n, [&](std::size_t i) {
      for (std::size_t c = 3 * i; c < 3 * i + 3; ++c) v[c] = (v[c] + half * f[c]) * implicit;
    });
    ++result.steps;
    if (params.track_energy) {
      const double k = kinetic_energy(v);
      if (!std::isfinite(k + potential))
        throw std::runtime_error("damped_md: non-finite energy at step " + std::to_string(step));
      result.max_energy_deviation = std::max(result.max_energy_deviation, std::abs(k + potential - e0));
    }
  }
  result.kinetic_end = kinetic_energy(v);
  result.potential_end = compute_forces(p, nlist, law, f).energy;
  result.neighbour_builds = nlist.builds();
  if (!std::isfinite(result.kinetic_end + result.potential_end))
    throw std::runtime_error("damped_md: non-finite energy after " + std::to_string(result.steps) + " steps");
  return result;
}

MdResult anneal(Packing& p, const ContactLaw& law, double temperature, double time,
                double damping, double dt, std::uint64_t seed, double skin) {
  if (!(std::isfinite(time) && time >= 0)) throw std::invalid_argument("anneal: time must be >= 0");
  std::vector<double> v = thermal_velocities(p.size(), temperature, seed);
  MdParams md;
  md.dt = dt;
  md.steps = static_cast<std::size_t>(std::llround(time / dt));
  md.damping = damping;
  md.skin = skin;
  return damped_md(p, v, law, md);
}

CompressionResult compress_stepwise(Packing& p, double phi, double phi_step,
                                    const ContactLaw& law, const FireParams& fire) {
  validate(p);
  if (!(phi > 0 && phi < 1)) throw std::invalid_argument("compress_stepwise: phi must lie in (0, 1)");
  if (!(std::isfinite(phi_step) && phi_step > 0))
    throw std::invalid_argument("compress_stepwise: phi_step must be positive");
  double volume = 0;  // sum of d^3, so that L = cbrt(volume pi / (6 phi))
  for (double d : p.diameters) volume += d * d * d;
  auto side = [&](double f) { return std::cbrt(volume * std::numbers::pi / (6.0 * f)); };
  double current = p.packing_fraction();
  if (phi < current * (1 - 1e-12))
    throw std::invalid_argument("compress_stepwise: target phi = " + num(phi) +
                                " is below the current volume fraction " + num(current));
  const auto start = std::chrono::steady_clock::now();
  CompressionResult result;
  while (true) {
    const bool last = current + phi_step >= phi * (1 - 1e-12);
    const double next = last ? phi : current + phi_step;
    const double L = side(next);
    const double scale = L / p.box.L;
    p.box.L = L;
    for_each_particle(p.size(), [&](std::size_t i) {
      for (std::size_t c = 3 * i; c < 3 * i + 3; ++c) p.positions[c] = p.box.wrap(scale * p.positions[c]);
    });
    ++result.increments;
    const FireResult r = minimise_fire(p, law, fire);
    result.fire_iterations += r.iterations;
    if (r.status == FireStatus::non_finite)
      throw std::runtime_error("compress_stepwise: relaxation at phi = " + num(next) + " " + r.describe(fire));
    if (!r.converged()) ++result.unconverged;
    current = next;
    if (last) break;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

Packing prepare_defected(const Packing& lattice, std::size_t remove, std::uint64_t seed,
                         double phi, const GenerationProtocol& protocol,
                         const ContactLaw& law, const FireParams& fire) {
  protocol.validate();
  using K = GenerationProtocol::Kind;
  const bool fixed = protocol.kind == K::stepwise && protocol.fixed_box;
  if (protocol.kind == K::stepwise && !fixed && protocol.phi_start > phi)
    throw std::invalid_argument("generation phi_start = " + num(protocol.phi_start) +
                                " must not exceed phi = " + num(phi));
  // Fixed box: removing sites without rescaling leaves phi N'/N (the lattice is at phi).
  const double phi_remove =
      fixed ? lattice.packing_fraction() * static_cast<double>(lattice.size() - remove) /
                  static_cast<double>(lattice.size())
            : (protocol.kind == K::stepwise ? protocol.phi_start : phi);
  // remove = 0 returns the lattice rescaled to phi_remove (unchanged bits when it is at phi).
  Packing p = remove_sites(lattice, remove, seed, phi_remove);
  if (protocol.kind == K::plain) return p;
  if (protocol.jitter > 0) jitter_positions(p, protocol.jitter, derived_seed(seed, 1));
  if ((protocol.kind == K::anneal || protocol.kind == K::stepwise) && protocol.anneal_time > 0)
    anneal(p, law, protocol.temperature, protocol.anneal_time, protocol.damping, protocol.md_dt,
           derived_seed(seed, 2), fire.skin);
  if (protocol.kind == K::stepwise) {
    FireParams step = fire;
    step.f_tol = protocol.step_f_tol;
    compress_stepwise(p, phi, protocol.phi_step, law, step);
  }
  return p;
}

}  // namespace gp
