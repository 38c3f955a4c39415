#pragma once
// Per-particle data for the per-particle map renderings: each realisation's positions and
// diameters (its packing file) with the stress change of one run (its response file), read
// once and kept for the next few figures, and the discs of the slabs a map shows.
//
// A particle's disc is its section by the map's plane (radius sqrt(r^2 - offset^2)), at its
// in-plane position in the face frame of PROTOCOL "Stress" (the same frame as the pixel maps),
// with its own sigma^{ee} rescaled like the pixel maps; the maps draw its cell around that
// position (particle_cells) in the colour of that value.
//
// On a lattice with vacancies (C2-like) every face of every realisation puts its slab's
// particles on the same sites, so the rendering is the mean per site over the six faces (the
// twelve side-view orientations) and all realisations, like the pixel map's mean but without
// its empty pixels. When the particles do not share sites (disordered packings), pooling has
// no meaning and the rendering is the first realisation's -z face (the light gray plane of
// Fig. 1), respectively its side slab y = y_s.
#include <cstddef>
#include <filesystem>
#include <list>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "figures/figure_common.hpp"
#include "kernels/core/packing.hpp"
#include "kernels/stress/stress_maps.hpp"
#include "render/map_plot.hpp"

namespace gp::figures::detail {

struct ParticleSample {
  StressSample sample;
  std::vector<double> diameters;
  double slab = 0;   // of the response's maps
  double force = 0;  // F of the run
};

// A per-particle panel's content: the cells of its slabs (particle_cells below) over the
// window [-half, half] (face maps: both axes; side views: along, with depths [0, half]).
struct PanelCells {
  std::vector<render::Cell> cells;
  double half = 0;  // L/2, d
};

class ParticleData {
 public:
  explicit ParticleData(std::filesystem::path run_dir) : run_dir_(std::move(run_dir)) {}
  // Every realisation of the configuration with its run (method, delta_d), in the results'
  // order. NothingToDraw when the results list no response file; io::FileError when a file is
  // gone, does not hold the run or does not match its packing. The packings of the last
  // configuration read are kept for its other runs.
  const std::vector<ParticleSample>& get(const ConfigSummary& config, const std::string& method, double delta_d);

  // The cells of the face slabs at depth h (particle_cells of face_discs, window L/2) and of
  // the side slabs (side_discs), made once per render and kept: the per-configuration map
  // pages, the pages across configurations, the side family and Figs. 2 and 6 show the same
  // panels. Throws as get.
  const PanelCells& face_cells(const ConfigSummary& config, const std::string& method, double delta_d, double h);
  const PanelCells& side_cells(const ConfigSummary& config, const std::string& method, double delta_d);
  // How many packing and response files this has read.
  std::size_t files_read() const { return files_read_; }

 private:
  using Key = std::tuple<std::string, std::string, double>;
  // (configuration, method, delta_d, side view?, depth; 0 for the side view)
  using PanelKey = std::tuple<std::string, std::string, double, bool, double>;
  std::filesystem::path run_dir_;
  std::list<std::pair<Key, std::vector<ParticleSample>>> recent_;  // the last few, newest first
  std::string packings_of_;                                         // the configuration of packings_
  std::vector<Packing> packings_;                                   // its realisations' packings
  std::map<PanelKey, PanelCells> panels_;
  std::size_t files_read_ = 0;
};

struct SlabDiscs {
  std::vector<render::Disc> discs;
  bool pooled = false;     // per-site means over faces and realisations
  std::size_t slabs = 1;   // slabs (face x realisation) drawn from
};

// The per-particle maps draw each disc as its particle's cell: the part of the map's plane
// nearer to its centre than to any other disc's (the in-plane Voronoi cell), within kCellReach
// of its centre. On a (001) layer of FCC the cells (squares of diagonal a/sqrt2 ~ 1 d) tile the
// plane, where the discs of true section leave 21 % of it between them, a grey lattice of gaps
// that at the 8 cm width reads as a hatch over the pale particles; vacancies, voids and the
// outside of a slab stay empty (the no-data colour), as no centre lies within reach.
inline constexpr double kCellReach = 0.75;  // d: beyond a (001) cell's half diagonal, 0.707 d
std::vector<render::Cell> particle_cells(const std::vector<render::Disc>& discs, double reach = kCellReach);

// The face slabs at depth h: discs in (u, v), values sigma h^2 / F, with the periodic images
// that reach into the window [-half_width, half_width]^2.
SlabDiscs face_discs(const std::vector<ParticleSample>& samples, double h, double half_width);
// The side slabs through the source: discs in (along, depth), values sigma z^2 / F with z the
// depth, depths in [0, depth_max].
SlabDiscs side_discs(const std::vector<ParticleSample>& samples, double half_width, double depth_max);

}  // namespace gp::figures::detail
