#include "cli/figure_progress.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

namespace gp::cli {

figures::FigureProgress figure_progress(bool quiet) {
  if (quiet) return {};
  struct State {
    bool live = ::isatty(STDERR_FILENO);
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    std::size_t last_quarter = 0;
  };
  auto state = std::make_shared<State>();
  return [state](std::size_t done, std::size_t total) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - state->start).count();
    char line[128];
    if (done == total) {
      std::snprintf(line, sizeof line, "greenpack: figures %zu/%zu in %.1f s", done, total, elapsed);
    } else if (done == 0) {
      std::snprintf(line, sizeof line, "greenpack: figures 0/%zu", total);
    } else {
      const double eta = elapsed * static_cast<double>(total - done) / static_cast<double>(done);
      std::snprintf(line, sizeof line, "greenpack: figures %zu/%zu, ETA %.0f s", done, total, eta);
    }
    if (state->live) {
      std::cerr << "\r\033[K" << line << (done == total ? "\n" : "") << std::flush;
      return;
    }
    const std::size_t quarter = total == 0 ? 4 : 4 * done / total;
    if (done == 0 || done == total || quarter > state->last_quarter) {
      state->last_quarter = quarter;
      std::cerr << line << '\n';
    }
  };
}

}  // namespace gp::cli
