#pragma once
// Progress of a run: per stage, realisations done out of the total, the elapsed time and an
// ETA. On a terminal one live line is redrawn; otherwise (CI, files) one plain log line per
// finished stage of a realisation, which names it by configuration and index ("C2,
// realisation 3"). The figure phase reports through `figures`: a count and an ETA on the one
// live line, or a log line per tenth of the figures. Thread-safe: flow-graph nodes report
// concurrently. A rank of a multi-rank MPI job prefixes its lines ("rank 1: "), each line
// written whole.
#include <chrono>
#include <cstddef>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace gp {

class Progress {
 public:
  Progress(std::vector<std::string> stages, std::size_t total, bool quiet, std::string prefix = "");
  // A stage of one realisation finished (computed, cached, skipped or failed).
  void done(const std::string& stage, const std::string& unit, const std::string& how, double seconds);
  // `done` of `total` figures are written (call with 0 first, then after each figure).
  void figures(std::size_t done, std::size_t total);
  void message(const std::string& line);  // a line that must always be printed (failures)
  void finish();

 private:
  double elapsed() const;
  void redraw();
  void write_line(const std::string& text) const;

  std::vector<std::string> stages_;
  std::map<std::string, std::size_t> done_;
  std::size_t total_;
  bool quiet_, live_;
  std::string prefix_;
  std::chrono::steady_clock::time_point start_;
  // The figure phase: its own clock, for its ETA.
  std::size_t figures_done_ = 0, figures_total_ = 0, figures_logged_ = 0;
  std::chrono::steady_clock::time_point figures_start_;
  std::mutex mutex_;
};

}  // namespace gp
