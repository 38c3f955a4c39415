#include "io/response_file.hpp"

#include <cmath>

#include "greenpack/version.hpp"
#include "io/hdf5_file.hpp"
#include "io/parameter_record.hpp"
#include "io/serialisers.hpp"

namespace gp::io {
namespace {

using i64 = std::int64_t;

const char* face_names[6] = {"px", "mx", "py", "my", "pz", "mz"};

void write_sum_rule(H5::Group& parent, const PlaneSumRule& s) {
  H5::Group g = parent.createGroup("sum_rule");
  write_matrix(g, "delta_T", std::vector<double>(s.delta_T.begin(), s.delta_T.end()), 3, 1, "k d");
  write_matrix(g, "delta_W_over_L", std::vector<double>(s.delta_W_over_L.begin(), s.delta_W_over_L.end()), 3, 1, "k d");
  set_attr(g, "max_relative_residual", s.max_relative_residual, "1");
}

std::array<double, 3> read_triple(const H5::Group& g, const std::string& name) {
  const std::vector<double> v = read_matrix(g, name, 1, nullptr);
  if (v.size() != 3) throw FileError(where(g) + ": '" + name + "' does not hold 3 values");
  return {v[0], v[1], v[2]};
}

PlaneSumRule read_sum_rule(const H5::Group& g) {
  PlaneSumRule s;
  s.delta_T = read_triple(g, "delta_T");
  s.delta_W_over_L = read_triple(g, "delta_W_over_L");
  s.max_relative_residual = get_double(g, "max_relative_residual");
  return s;
}

}  // namespace

void write_response_file(const std::filesystem::path& path, const ResponseResult& result,
                         const ResponseSpec& spec, const RelaxedPacking& rp,
                         const std::string& packing_path) {
  write_atomically(path, [&](H5::H5File& file) {
    H5::Group g = file.createGroup("/response");
    set_attr(g, "format", std::string(response_format));
    set_attr(g, "version", std::string(version_string));
    set_attr(g, "packing_file", packing_path);
    set_attr(g, "N", static_cast<i64>(rp.packing.size()), "1");
    set_attr(g, "L", rp.packing.box.L, "d");
    set_attr(g, "law", rp.spec.law);
    set_attr(g, "source", static_cast<i64>(result.centre), "1");
    write_matrix(g, "origin", {result.origin.x, result.origin.y, result.origin.z}, 1, 3, "d");
    set_attr(g, "slab", result.slab, "d");
    Workflow parameters;
    parameters.response = spec;
    write_parameter_record(g, Stage::response, parameters);
    set_attr(g, "runs", static_cast<i64>(result.runs.size()), "1");
    parameters.packing = rp.spec;
    H5::Group packing = g.createGroup("packing");
    write_parameter_record(packing, Stage::packing, parameters);
    std::vector<double> sources(result.sources.begin(), result.sources.end());
    write_matrix(g, "sources", sources, sources.size(), 1, "1");
    for (std::size_t r = 0; r < result.runs.size(); ++r) {
      const ResponseRun& run = result.runs[r];
      H5::Group rg = g.createGroup("run_" + std::to_string(r));
      set_attr(rg, "method", to_string(run.method));
      set_attr(rg, "delta_d", run.delta_d, "d");
      set_attr(rg, "F", run.force, "k d");
      set_attr(rg, "iterations", static_cast<i64>(run.iterations), "1");
      set_attr(rg, "residual", run.residual, run.method == ResponseMethod::linear ? "1" : "k d");  // relative, or max|F|
      set_attr(rg, "seconds", run.seconds, "s");
      set_attr(rg, "contacts_broken", static_cast<i64>(run.contacts_broken), "1");
      set_attr(rg, "contacts_made", static_cast<i64>(run.contacts_made), "1");
      set_attr(rg, "max_displacement", run.max_displacement, "d");
      set_attr(rg, "linear_difference", run.linear_difference, "1");
      write_sum_rule(rg, run.sum_rule);
      const std::size_t n = run.stress.size();
      write_matrix(rg, "displacement", run.displacement, n, 3, "d");
      std::vector<double> stress;
      stress.reserve(6 * n);
      for (const auto& t : run.stress) stress.insert(stress.end(), t.begin(), t.end());
      write_matrix(rg, "stress", stress, n, 6, "k/d");
      write_map(rg, "side_view", run.side);
      for (std::size_t k = 0; k < run.depths.size(); ++k) {
        const DepthMaps& d = run.depths[k];
        H5::Group dg = rg.createGroup("depth_" + std::to_string(k));
        set_attr(dg, "depth", d.depth, "d");
        write_map(dg, "mean", d.mean);
        for (std::size_t f = 0; f < 6; ++f) write_map(dg, std::string("face_") + face_names[f], d.faces[f]);
        set_attr(dg, "background", d.background, "k/d");
        write_profile(dg, "cut", d.cut);
        write_profile(dg, "radial", d.radial);
        set_attr(dg, "widths", static_cast<i64>(d.widths.size()), "1");
        for (std::size_t w = 0; w < d.widths.size(); ++w) {
          H5::Group wg = dg.createGroup("width_" + std::to_string(w));
          set_attr(wg, "width", d.widths[w].width, "d");
          write_profile(wg, "cut", d.widths[w].cut);
          write_profile(wg, "radial", d.widths[w].radial);
        }
      }
    }
    // The first run is the file's headline result.
    g.link(H5L_TYPE_SOFT, "/response/run_0/displacement", "displacement");
    g.link(H5L_TYPE_SOFT, "/response/run_0/stress", "stress");
  });
}

namespace {

// The /response group of a response file, its format checked; `without_maps`: a reader that
// reads no map also takes greenpack-response/2 (response_file.hpp).
H5::Group response_group(const H5::H5File& file, bool without_maps = false) {
  const H5::Group g = file.openGroup("response");
  const std::string format = get_string(g, "format");
  if (format != response_format && !(without_maps && format == "greenpack-response/2"))
    // the stage cache computes such a file again
    throw FileError(where(g) + ": format is '" + format + "' (another greenpack version), this one reads '" +
                    std::string(response_format) + "'");
  return g;
}

// A run's method, delta_d and F.
ResponseRun read_run_head(const H5::Group& rg) {
  ResponseRun run;
  run.method = get_string(rg, "method") == "linear" ? ResponseMethod::linear : ResponseMethod::nonlinear;
  run.delta_d = get_double(rg, "delta_d");
  run.force = get_double(rg, "F");
  return run;
}

// A run's depth groups in order, each with its depth, headline cut and background; `more`
// reads the rest of a depth group (the summary's maps and widths).
template <class More>
std::vector<DepthMaps> read_depths(const H5::Group& rg, More more) {
  std::vector<DepthMaps> out;
  for (std::size_t k = 0;; ++k) {
    const std::string dn = "depth_" + std::to_string(k);
    if (!rg.nameExists(dn)) break;
    const H5::Group dg = rg.openGroup(dn);
    DepthMaps d;
    d.depth = get_double(dg, "depth");
    d.cut = read_realisation_profile(dg, "cut");
    d.background = get_double(dg, "background");
    more(dg, d);
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace

ResponseResult read_response_summary(const std::filesystem::path& path, Workflow* parameters) {
  H5::H5File file = open_for_reading(path);
  if (!has_group(file, "response")) throw FileError(path.string() + ": no /response group (not a response file)");
  try {
    const H5::Group g = response_group(file);
    if (parameters) {
      read_parameter_record(g, Stage::response, *parameters, {});
      // Without its packing's record a file cannot be matched to a key: it was written before
      // response files carried one, and is recomputed rather than compared on defaults.
      if (!has_group(g, "packing"))
        throw CacheMismatch(path.string() + ": has no record of its packing's parameters (an older response file)");
      read_parameter_record(g.openGroup("packing"), Stage::packing, *parameters, {});
    }
    ResponseResult result;
    for (double s : read_matrix(g, "sources", 1, nullptr)) result.sources.push_back(static_cast<std::size_t>(s));
    result.centre = static_cast<std::size_t>(get_int(g, "source"));
    // Files written before the source seam hold inflations.
    if (has_attr(g, "source_kind")) {
      try {
        result.source_kind = parse_source_kind(get_string(g, "source_kind"));
        result.axis = parse_axis(get_string(g, "axis"));
      } catch (const std::invalid_argument& e) {
        throw FileError(where(g) + ": " + e.what());
      }
    }
    if (g.nameExists("origin")) {
      const std::vector<double> o = read_matrix(g, "origin", 3, nullptr);
      result.origin = {o[0], o[1], o[2]};
    }
    result.slab = get_double(g, "slab");
    const std::size_t runs = static_cast<std::size_t>(get_int(g, "runs"));
    for (std::size_t r = 0; r < runs; ++r) {
      const H5::Group rg = child(g, "run_" + std::to_string(r));
      ResponseRun run = read_run_head(rg);
      run.iterations = static_cast<std::size_t>(get_int(rg, "iterations"));
      run.residual = get_double(rg, "residual");
      run.seconds = get_double(rg, "seconds");
      run.contacts_broken = static_cast<std::size_t>(get_int(rg, "contacts_broken"));
      run.contacts_made = static_cast<std::size_t>(get_int(rg, "contacts_made"));
      run.max_displacement = get_double(rg, "max_displacement");
      run.linear_difference = get_double(rg, "linear_difference");
      run.sum_rule = read_sum_rule(child(rg, "sum_rule"));
      run.side = read_map(rg, "side_view");
      run.depths = read_depths(rg, [](const H5::Group& dg, DepthMaps& d) {
        d.mean = read_map(dg, "mean");
        d.radial = read_realisation_profile(dg, "radial");
        const std::size_t widths = static_cast<std::size_t>(get_int(dg, "widths"));
        for (std::size_t w = 0; w < widths; ++w) {
          const H5::Group wg = child(dg, "width_" + std::to_string(w));
          d.widths.push_back({get_double(wg, "width"), read_realisation_profile(wg, "cut"),
                              read_realisation_profile(wg, "radial")});
        }
      });
      result.runs.push_back(std::move(run));
    }
    return result;
  } catch (const H5::Exception& e) {
    throw FileError(path.string() + ": malformed response file: " + hdf5_error_text(e));
  }
}

ResponseResult read_response_cuts(const std::filesystem::path& path) {
  H5::H5File file = open_for_reading(path);
  if (!has_group(file, "response")) throw FileError(path.string() + ": no /response group (not a response file)");
  try {
    const H5::Group g = response_group(file, true);
    ResponseResult result;
    const std::size_t runs = static_cast<std::size_t>(get_int(g, "runs"));
    for (std::size_t r = 0; r < runs; ++r) {
      const H5::Group rg = child(g, "run_" + std::to_string(r));
      ResponseRun run = read_run_head(rg);
      run.depths = read_depths(rg, [](const H5::Group&, DepthMaps&) {});  // no maps
      result.runs.push_back(std::move(run));
    }
    return result;
  } catch (const H5::Exception& e) {
    throw FileError(path.string() + ": malformed response file: " + hdf5_error_text(e));
  }
}

ResponseParticles read_response_particles(const std::filesystem::path& path, const std::string& method,
                                          double delta_d) {
  H5::H5File file = open_for_reading(path);
  if (!file.nameExists("response")) throw FileError(path.string() + ": no /response group (not a response file)");
  try {
    const H5::Group g = response_group(file, true);
    ResponseParticles out;
    out.source = static_cast<std::size_t>(get_int(g, "source"));
    out.slab = get_double(g, "slab");
    const std::size_t n = static_cast<std::size_t>(get_int(g, "N"));
    const std::size_t runs = static_cast<std::size_t>(get_int(g, "runs"));
    for (std::size_t r = 0; r < runs; ++r) {
      const H5::Group rg = child(g, "run_" + std::to_string(r));
      const double dd = get_double(rg, "delta_d");
      if (get_string(rg, "method") != method || std::abs(dd - delta_d) > 1e-12 * std::abs(delta_d)) continue;
      out.force = get_double(rg, "F");
      std::size_t rows = 0;
      const std::vector<double> flat = read_matrix(rg, "stress", 6, &rows);
      if (rows != n) throw FileError(where(rg) + ": stress has " + std::to_string(rows) + " rows, N = " + std::to_string(n));
      out.stress.resize(n);
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t c = 0; c < 6; ++c) out.stress[i][c] = flat[6 * i + c];
      return out;
    }
    throw FileError(path.string() + ": no " + method + " run with delta_d = " + std::to_string(delta_d));
  } catch (const H5::Exception& e) {
    throw FileError(path.string() + ": malformed response file: " + e.getDetailMsg());
  }
}

}  // namespace gp::io
