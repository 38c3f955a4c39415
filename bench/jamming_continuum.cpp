#include "jamming_continuum.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <stdexcept>

#include "analysis/ensemble.hpp"
#include "analysis/error.hpp"
#include "jamming_common.hpp"
#include "kernels/response/response_state.hpp"
#include "kernels/response/source.hpp"
#include "render/line_plot.hpp"

namespace gp::bench {

namespace {

using analysis::ContinuumSample;

// One choice of the definition's free parameters; the first is the headline.
struct Variant {
  const char* name;
  std::size_t width;     // index into spread_widths
  double shell;          // dr, d
  double reach, margin;  // r_max = reach L - margin
  double fit_box;        // the fit window starts at fit_box L, or (fit_box = 0) at
  double fit_source;     // fit_source d beyond the source's particles
  double threshold;      // E at which the response counts as continuum-like
};
const std::vector<Variant> variants = {
    {"headline: w = 0.3 d, dr = 0.5 d, r < L/2 - 1 d, fit r >= L/4, E = 1", 0, 0.5, 0.5, 1.0, 0.25, 0, 1.0},
    {"threshold E = 0.75", 0, 0.5, 0.5, 1.0, 0.25, 0, 0.75},
    {"threshold E = 1.5", 0, 0.5, 0.5, 1.0, 0.25, 0, 1.5},
    {"shells dr = 0.25 d", 0, 0.25, 0.5, 1.0, 0.25, 0, 1.0},
    {"shells dr = 1 d", 0, 1.0, 0.5, 1.0, 0.25, 0, 1.0},
    {"spread w = 0.5 d", 1, 0.5, 0.5, 1.0, 0.25, 0, 1.0},
    {"fit r >= 2 d beyond the source", 0, 0.5, 0.5, 1.0, 0, 2.0, 1.0},
    {"fit r >= L/3", 0, 0.5, 0.5, 1.0, 1.0 / 3.0, 0, 1.0},
    {"r < L/4, fit r >= 2 d beyond the source", 0, 0.5, 0.25, 0.0, 0, 2.0, 1.0},
};
constexpr double kept_reach = 0.5;         // of L: the samples keep the particles within it
constexpr double first_shell_gap = 1.0;    // d beyond the source's particles: past 2 w of every spread
constexpr double ref_distance = 2.25;      // d beyond the source's particles, as the fluctuation ratio's
constexpr double spread_cutoff = 6.0;      // |k| <= 6 / w

double r_max_of(const Variant& v, const ContinuumSet& s) { return v.reach * s.box - v.margin; }
double fit_from(const Variant& v, const ContinuumSet& s) { return v.fit_box > 0 ? v.fit_box * s.box : s.source_reach + v.fit_source; }
analysis::ShellGrid grid_of(const Variant& v, const ContinuumSet& s) {
  return {s.source_reach + first_shell_gap, r_max_of(v, s), v.shell};
}

// E at the reference distance: the first shell centred at least ref_distance beyond the source.
double e_at_reference(const analysis::ContinuumDeviation& e, double source_reach) {
  for (std::size_t k = 0; k < e.r.size(); ++k)
    if (e.r[k] >= source_reach + ref_distance - 1e-9) return std::isfinite(e.ratio[k]) ? e.ratio[k] : NAN;
  return NAN;
}

// The reference shell's bounds of the headline grid.
std::pair<double, double> reference_shell(const ContinuumSet& s) {
  const analysis::ShellGrid g = grid_of(variants.front(), s);
  const double k = std::ceil((s.source_reach + ref_distance - 1e-9 - g.r_min) / g.width - 0.5);
  const double lo = g.r_min + k * g.width;
  return {lo, lo + g.width};
}

struct VariantResult {
  analysis::Compliances c;
  analysis::ContinuumDeviation e;
  double l_star = NAN, e_ref = NAN;
};

VariantResult measure(const ContinuumSet& s, const Variant& v, const std::vector<std::size_t>& pick) {
  VariantResult out;
  const std::vector<ContinuumSample>& all = s.by_width[v.width];
  out.c = analysis::fit_compliances(all, pick, fit_from(v, s), r_max_of(v, s));
  out.e = analysis::continuum_deviation(all, pick, grid_of(v, s), out.c);
  out.l_star = analysis::deviation_length(out.e, v.threshold);
  out.e_ref = e_at_reference(out.e, s.source_reach);
  return out;
}

std::vector<std::size_t> all_samples(const ContinuumSet& s) {
  std::vector<std::size_t> every(s.realisation.size());
  for (std::size_t i = 0; i < every.size(); ++i) every[i] = i;
  return every;
}

// |D - tr D I / 3| / (|tr D| / sqrt 3): the deviatoric part against the isotropic one (Frobenius).
double anisotropy(const analysis::Dipole& d) {
  const double t = d[0] + d[4] + d[8];
  double dev = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double x = d[3 * a + b] - (a == b ? t / 3 : 0.0);
      dev += x * x;
    }
  return std::sqrt(dev) / (std::abs(t) / std::sqrt(3.0));
}

// "| variant | phi_1 | ... |" and its rule, with `extra` columns after the phi.
void variant_header(std::ostream& out, const std::vector<double>& phi, const std::vector<std::string>& extra) {
  out << "| variant |";
  for (double p : phi) out << ' ' << num(p, "%.3f") << " |";
  for (const std::string& e : extra) out << ' ' << e << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < phi.size() + extra.size(); ++i) out << "---|";
  out << '\n';
}

std::string e_text(const analysis::ContinuumDeviation& e) {
  std::string s;
  for (std::size_t k = 0; k < e.r.size(); ++k) s += (k ? " " : "") + num(e.r[k], "%.3g") + ":" + num(e.ratio[k], "%.2f");
  return s.empty() ? "-" : s;
}

std::string estimate(const std::vector<double>& v, const char* format) {
  std::vector<double> finite;
  for (double x : v)
    if (std::isfinite(x)) finite.push_back(x);
  if (finite.empty()) return "-";
  const analysis::Estimate e = analysis::ensemble_mean(finite);
  return num(e.mean, format) + " +- " + num(e.error, "%.2g");
}

void write_plot(const std::filesystem::path& path, const std::vector<double>& dz, const std::vector<ContinuumLengths>& l,
                const LengthFit& fit, const std::vector<double>& q_ref, const std::vector<Interval>& q_iv, std::ostream& out) {
  const bool lengths = fit.defined;
  render::LinePlot plot;
  plot.title = lengths ? "l* against the source's continuum field" : "2.25 d beyond the source";
  plot.x = {"#gDz", "", true};
  plot.y = lengths ? render::AxisLabel{"l*", "d"} : render::AxisLabel{"E or Q", "", true};
  plot.log_x = plot.log_y = true;
  // shift: a factor on Delta z that sets the second series' bars beside the first's.
  auto add = [&](const std::vector<double>& y, const std::vector<Interval>& iv, const char* label, render::Rgb colour,
                 render::Marker marker, double shift) {
    render::Series s;
    s.label = label;
    s.style.colour = colour;
    s.style.marker = marker;
    for (std::size_t i = 0; i < dz.size(); ++i) {
      if (!(dz[i] > 0) || !std::isfinite(y[i]) || !(y[i] > 0)) continue;
      s.x.push_back(dz[i] * shift);
      s.y.push_back(y[i]);
      if (std::isfinite(iv[i].lo) && iv[i].lo > 0 && std::isfinite(iv[i].hi)) {
        render::Series bar;
        bar.style = {colour, render::Marker::none, false, render::LineStyle::solid};
        bar.x = {dz[i] * shift, dz[i] * shift};
        bar.y = {iv[i].lo, iv[i].hi};
        plot.series.push_back(bar);
      }
    }
    if (!s.x.empty()) plot.series.push_back(s);
  };
  std::vector<double> y;
  std::vector<Interval> iv;
  for (const ContinuumLengths& c : l) {
    y.push_back(c.failure.empty() ? (lengths ? c.l_star[0] : c.e_ref[0]) : NAN);
    iv.push_back(c.failure.empty() ? (lengths ? c.l_star_interval[0] : c.e_ref_interval[0]) : Interval{});
  }
  add(y, iv, lengths ? "l* (95 % bootstrap)" : "E, the source's own continuum field", {0, 0, 0}, render::Marker::circle, 1.0);
  if (!lengths) {
    add(q_ref, q_iv, "Q, disorder-averaged radial field", {200, 0, 0}, render::Marker::square, 1.04);
    render::Series one;
    one.style = {{0, 140, 0}, render::Marker::none, false, render::LineStyle::dotted};
    one.label = "E = 1";  // data: the axis reaches down to it
    double lo = INFINITY, hi = 0;
    for (double x : dz)
      if (x > 0) lo = std::min(lo, x), hi = std::max(hi, x);
    one.x = {lo, hi};
    one.y = {1, 1};
    if (hi > 0) plot.series.push_back(one);
  } else {
    add_length_law(plot, dz, fit);
  }
  bool any = false;
  for (const auto& s : plot.series) any = any || (s.data && !s.label.empty());
  if (!any) {
    out << "\nnothing defined to plot; " << path.string() << " not written\n";
    return;
  }
  render::write_line_plot_png(path, plot, {{"Software", "greenpack bench/jamming_study"}});
  out << "\nplot written to " << path.string() << '\n';
}

}  // namespace

std::size_t continuum_variants() { return variants.size(); }

void add_continuum_realisation(ContinuumSet& set, std::size_t realisation, const RelaxedPacking& rp,
                               const ResponseResult& rr, const std::vector<double>& u) {
  if (rr.source_kind != SourceKind::inflation)
    throw std::invalid_argument("continuum measure: the source is a " + to_string(rr.source_kind) +
                                " force, not an inflation: its leading term is not a force dipole");
  if (rr.runs.empty() || !(rr.runs.front().delta_d > 0)) throw std::invalid_argument("continuum measure: no inflation run");
  const Packing& p = rp.packing;
  const std::size_t n = p.size();
  if (u.size() != 3 * n) throw std::invalid_argument("continuum measure: a displacement that does not match its packing");
  if (set.by_width.empty()) {
    set.box = p.box.L;
    set.by_width.resize(spread_widths.size());
  } else if (p.box.L != set.box) {
    throw std::invalid_argument("continuum measure: realisations of one phi in boxes of different sides");
  }
  // The first-order load of the inflation, made as the response made it (linear_response.hpp).
  const ContactLaw law = rp.spec.contact_law();
  const ResponseState state = response_state(p, law);
  const std::vector<bool> active = state.active();
  const Source source = inflation_source(p, rr.centre, rr.sources);
  const std::vector<double> g = source_force(p, state.nlist, law, source.diameter_rate, active);
  std::vector<bool> in_source(n, false);
  for (std::size_t s : rr.sources) {
    in_source.at(s) = true;
    set.source_reach = std::max(set.source_reach, norm(p.box.separation(rr.origin, p.position(s))));
  }
  std::vector<double> offsets, loaded_offsets, loads;
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < n; ++i) {
    if (!active[i]) continue;
    const Vec3 d = p.box.separation(rr.origin, p.position(i));
    at.push_back(i);
    offsets.insert(offsets.end(), {d.x, d.y, d.z});
    if (g[3 * i] != 0 || g[3 * i + 1] != 0 || g[3 * i + 2] != 0) {
      loaded_offsets.insert(loaded_offsets.end(), {d.x, d.y, d.z});
      loads.insert(loads.end(), {g[3 * i], g[3 * i + 1], g[3 * i + 2]});
    }
  }
  analysis::Dipole dipole = analysis::force_dipole(loaded_offsets, loads);
  for (double& x : dipole) x *= rr.runs.front().delta_d;
  set.delta_d = rr.runs.front().delta_d;
  set.dipole.push_back(dipole);
  for (std::size_t w = 0; w < spread_widths.size(); ++w) {
    analysis::DipoleField f = analysis::periodic_dipole_field(offsets, dipole, p.box.L, {spread_widths[w], spread_cutoff});
    analysis::subtract_mean(f.transverse);
    analysis::subtract_mean(f.longitudinal);
    ContinuumSample s;
    for (std::size_t k = 0; k < at.size(); ++k) {
      const std::size_t i = at[k];
      const double* x = &offsets[3 * k];
      if (in_source[i] || std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) >= kept_reach * p.box.L) continue;
      for (int c = 0; c < 3; ++c) {
        s.offset.push_back(x[c]);
        s.displacement.push_back(u[3 * i + c]);
        s.transverse.push_back(f.transverse[3 * k + c]);
        s.longitudinal.push_back(f.longitudinal[3 * k + c]);
      }
    }
    set.by_width[w].push_back(std::move(s));
  }
  set.realisation.push_back(realisation);
}

double continuum_length(const ContinuumSet& set, std::size_t variant, const std::vector<std::size_t>& pick) {
  try {
    return measure(set, variants.at(variant), pick).l_star;
  } catch (const analysis::AnalysisError&) {
    return NAN;
  }
}

ContinuumLengths continuum_lengths(const ContinuumSet& set, std::size_t resamples, std::uint64_t seed) {
  ContinuumLengths out;
  const std::vector<std::size_t> every = all_samples(set);
  if (every.size() < 2) {
    out.failure = "fewer than 2 responses";
    return out;
  }
  // The headline must be measurable; a variant that is not (a fit window empty in a small
  // box beyond a large source, say) is reported as such, beside the others.
  for (const Variant& v : variants) {
    try {
      const VariantResult r = measure(set, v, every);
      if (&v == &variants.front()) {
        out.headline = r.e;
        out.compliances = r.c;
        out.moduli = analysis::elastic_moduli(r.c);
      }
      out.l_star.push_back(r.l_star);
      out.e_ref.push_back(r.e_ref);
      out.note.push_back(std::isfinite(r.l_star) ? "" : r.e.ratio.back() >= v.threshold ? "> r_max" : "< first shell");
    } catch (const analysis::AnalysisError& e) {
      if (&v == &variants.front()) {
        out = ContinuumLengths{};
        out.failure = e.what();
        return out;
      }
      out.l_star.push_back(NAN);
      out.e_ref.push_back(NAN);
      out.note.push_back("not measured");
    }
  }
  const auto [lo, hi] = reference_shell(set);
  for (const ContinuumSample& s : set.by_width[0]) out.e_ref_each.push_back(analysis::sample_deviation(s, lo, hi, out.compliances));
  const std::size_t nv = variants.size();
  std::vector<Interval> iv(2 * nv + 4);
  if (resamples > 0)
    iv = analysis::bootstrap_intervals(every.size(), resamples, seed, 2 * nv + 4, [&](const auto& pick) {
      std::vector<double> f(2 * nv + 4, NAN);
      for (std::size_t k = 0; k < nv; ++k) {
        try {
          const VariantResult r = measure(set, variants[k], pick);
          f[k] = r.l_star;
          f[nv + k] = r.e_ref;
          if (k == 0) {
            const analysis::ElasticModuli m = analysis::elastic_moduli(r.c);
            f[2 * nv] = m.shear;
            f[2 * nv + 1] = m.bulk;
            f[2 * nv + 2] = m.poisson;
            f[2 * nv + 3] = m.shear / m.bulk;
          }
        } catch (const analysis::AnalysisError&) {
        }
      }
      return f;
    });
  out.l_star_interval.assign(iv.begin(), iv.begin() + static_cast<std::ptrdiff_t>(nv));
  out.e_ref_interval.assign(iv.begin() + static_cast<std::ptrdiff_t>(nv), iv.begin() + static_cast<std::ptrdiff_t>(2 * nv));
  out.moduli_interval.assign(iv.begin() + static_cast<std::ptrdiff_t>(2 * nv), iv.end());
  return out;
}

void print_continuum_study(std::ostream& out, const std::vector<double>& phi, const std::vector<double>& delta_z,
                           const std::vector<std::vector<double>>& delta_z_each, const std::vector<ContinuumSet>& sets,
                           std::size_t paths, std::size_t resamples, std::uint64_t seed, const std::vector<double>& q_ref,
                           const std::vector<Interval>& q_ref_interval, const std::filesystem::path& plot) {
  std::vector<ContinuumLengths> lengths;
  for (const ContinuumSet& s : sets) lengths.push_back(continuum_lengths(s, resamples, seed));
  out << "\nThe source's force dipole and the moduli fitted to the pooled responses (" << variants.front().name
      << "; mean +- standard error over the realisations, 95 % bootstrap intervals over them)\n\n"
         "| phi | Delta z | realisations | tr D / delta_d (k d) | \\|D_dev\\| / \\|D_iso\\| | G (k/d) | 95 % | B (k/d) | 95 % "
         "| nu | 95 % | G / B | 95 % |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < sets.size(); ++i) {
    std::vector<double> trace, aniso;
    for (const analysis::Dipole& d : sets[i].dipole) {
      trace.push_back((d[0] + d[4] + d[8]) / sets[i].delta_d);
      aniso.push_back(anisotropy(d));
    }
    const ContinuumLengths& c = lengths[i];
    out << "| " << num(phi[i], "%.4f") << " | " << num(delta_z[i], "%.3f") << " | " << sets[i].realisation.size() << " | "
        << estimate(trace, "%.4g") << " | " << estimate(aniso, "%.3f") << " | ";
    if (!c.failure.empty()) {
      out << "not measured: " << c.failure << " | - | - | - | - | - | - | - |\n";
      continue;
    }
    const auto& m = c.moduli_interval;
    out << num(c.moduli.shear, "%.4g") << " | " << interval(m[0], "%.3g") << " | " << num(c.moduli.bulk, "%.4g") << " | "
        << interval(m[1], "%.3g") << " | " << num(c.moduli.poisson, "%.3f") << " | " << interval(m[2], "%.3f") << " | "
        << num(c.moduli.shear / c.moduli.bulk, "%.3f") << " | " << interval(m[3], "%.3f") << " |\n";
  }
  out << "\nResponse length l* against each realisation's own continuum field (" << variants.front().name
      << "; E(r) at shell centre r:E)\n\n| phi | Delta z | L (d) | E(r) | l* (d) | l* 95 % | E 2.25 d beyond the source | 95 % "
         "| per realisation: mean +- SD [min, max] |\n|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const ContinuumLengths& c = lengths[i];
    out << "| " << num(phi[i], "%.4f") << " | " << num(delta_z[i], "%.3f") << " | " << num(sets[i].box, "%.3g") << " | ";
    if (!c.failure.empty()) {
      out << "not measured: " << c.failure << " | - | - | - | - | - |\n";
      continue;
    }
    std::vector<double> each;
    for (double e : c.e_ref_each)
      if (std::isfinite(e)) each.push_back(e);
    std::string scatter = "-";
    if (each.size() >= 2) {
      double mean = 0, sd = 0;
      for (double e : each) mean += e / static_cast<double>(each.size());
      for (double e : each) sd += (e - mean) * (e - mean) / static_cast<double>(each.size() - 1);
      scatter = num(mean, "%.3g") + " +- " + num(std::sqrt(sd), "%.2g") + " [" + num(*std::min_element(each.begin(), each.end()), "%.3g") +
                ", " + num(*std::max_element(each.begin(), each.end()), "%.3g") + "]";
    }
    out << e_text(c.headline) << " | " << num(c.l_star[0], "%.3g") << (c.note[0].empty() ? "" : " (" + c.note[0] + ")") << " | "
        << interval(c.l_star_interval[0], "%.3g") << " | " << num(c.e_ref[0], "%.3g") << " | " << interval(c.e_ref_interval[0], "%.3g")
        << " | " << scatter << " |\n";
  }
  // Per variant: l* and E at the reference distance per phi, and l* = A Delta z^e.
  std::vector<LengthFit> fits;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    std::vector<double> l;
    std::vector<Interval> iv;
    for (const ContinuumLengths& c : lengths) {
      l.push_back(c.failure.empty() ? c.l_star[v] : NAN);
      iv.push_back(c.failure.empty() ? c.l_star_interval[v] : Interval{});
    }
    fits.push_back(fit_length(delta_z, l, iv));
  }
  std::vector<std::vector<std::size_t>> sample_realisation;
  std::vector<std::vector<Interval>> length_intervals;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    sample_realisation.push_back(sets[i].realisation);
    length_intervals.push_back(lengths[i].l_star_interval);
  }
  const std::vector<Interval> exponent_iv = path_exponent_intervals(
      paths, resamples, seed, sample_realisation, delta_z_each, fits, length_intervals,
      [&](std::size_t i, std::size_t v, const std::vector<std::size_t>& pick) { return continuum_length(sets[i], v, pick); });
  out << "\nl* (d) against the source's continuum field per phi under each variant, and l* = A Delta z^e (weighted by the "
         "intervals)\n\n";
  variant_header(out, phi, {"points", "e +- se (dof)", "95 % bootstrap", "t against -1", "p-value", "verdict"});
  for (std::size_t v = 0; v < variants.size(); ++v) {
    out << "| " << variants[v].name << " |";
    for (const ContinuumLengths& c : lengths)
      out << ' ' << (!c.failure.empty() ? "-" : std::isfinite(c.l_star[v]) ? num(c.l_star[v], "%.3g") : c.note[v]) << " |";
    const LengthFit& f = fits[v];
    if (!f.defined) {
      out << ' ' << f.used.size() << " | fewer than 3 defined | - | - | - | - |\n";
      continue;
    }
    out << ' ' << f.used.size() << " | " << num(f.fit.exponent, "%.3f") << " +- " << num(f.fit.exponent_error, "%.3f") << " ("
        << f.fit.dof << ") | " << interval(exponent_iv[v], "%.3f") << " | " << num(f.against_minus_one.t, "%.2f") << " | "
        << num(f.against_minus_one.p_value, "%.2g") << " | " << f.against_minus_one.verdict << " |\n";
  }
  out << "\nE 2.25 d beyond the source per phi under each variant [95 % bootstrap]\n\n";
  variant_header(out, phi, {});
  for (std::size_t v = 0; v < variants.size(); ++v) {
    out << "| " << variants[v].name << " |";
    for (const ContinuumLengths& c : lengths)
      out << ' ' << (c.failure.empty() ? num(c.e_ref[v], "%.3g") + " " + interval(c.e_ref_interval[v], "%.2g") : "-") << " |";
    out << '\n';
  }
  out.flush();
  if (!plot.empty()) write_plot(plot, delta_z, lengths, fits.front(), q_ref, q_ref_interval, out);
}

}  // namespace gp::bench
