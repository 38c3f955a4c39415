#pragma once
// The error bars of Fig. 4 and the peaks family: the standard errors of W and Delta r_peak at
// each depth over the realisations whose own central cut is double-peaked there. They need
// every realisation's response file; a configuration's files are read once per render, for all
// its responses together (one file holds every run of its realisation), and the errors kept
// for every later page that shows one of them.
#include <filesystem>
#include <map>
#include <vector>

#include "results/ensemble_results.hpp"

namespace gp::figures::detail {

// Per depth of the response (in its order), d; NaN where fewer than two realisations are
// double-peaked.
struct FeatureErrors {
  std::vector<double> width, separation;
};

class FeatureErrorCache {
 public:
  explicit FeatureErrorCache(std::filesystem::path run_dir) : run_dir_(std::move(run_dir)) {}
  // The errors of r, one of c's responses. io::FileError when a response file of c is gone or
  // damaged.
  const FeatureErrors& get(const ConfigSummary& c, const ResponseSummary& r);
  // How many response files this cache has read (each at most once).
  std::size_t files_read() const { return files_read_; }

 private:
  std::filesystem::path run_dir_;
  std::map<const ResponseSummary*, FeatureErrors> errors_;  // the results outlive the render
  std::size_t files_read_ = 0;
};

}  // namespace gp::figures::detail
