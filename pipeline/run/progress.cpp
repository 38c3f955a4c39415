#include "run/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>

namespace gp {
namespace {

// "12 s", "3 min 05 s".
std::string duration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%ld s", s);
  else
    std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  return buf;
}

// "elapsed 12 s, ETA 30 s" (no ETA before the first or after the last item).
std::string timing(double elapsed, std::size_t done, std::size_t total) {
  std::string out = "elapsed " + duration(elapsed);
  if (done > 0 && done < total)
    out += ", ETA " + duration(elapsed * static_cast<double>(total - done) / static_cast<double>(done));
  return out;
}

}  // namespace

Progress::Progress(std::vector<std::string> stages, std::size_t total, bool quiet, std::string prefix)
    : stages_(std::move(stages)), total_(total), quiet_(quiet), live_(!quiet && ::isatty(STDERR_FILENO)),
      prefix_(std::move(prefix)), start_(std::chrono::steady_clock::now()) {}

void Progress::write_line(const std::string& text) const {
  // One write per line: the ranks of an MPI job share one stderr, and a line written piecewise
  // would interleave with another rank's.
  std::cerr << (prefix_ + text + '\n') << std::flush;
}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::done(const std::string& stage, const std::string& unit, const std::string& how, double seconds) {
  const std::lock_guard lock(mutex_);
  ++done_[stage];
  if (quiet_) return;
  if (live_) {
    redraw();
    return;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f s", seconds);
  write_line("[" + stage + "] " + unit + ": " + how + " (" + buf + "), " + std::to_string(done_[stage]) + "/" +
             std::to_string(total_) + ", elapsed " + duration(elapsed()));
}

void Progress::figures(std::size_t done, std::size_t total) {
  const std::lock_guard lock(mutex_);
  if (done == 0 || figures_total_ != total) {
    figures_start_ = std::chrono::steady_clock::now();
    figures_logged_ = 0;
  }
  figures_done_ = done;
  figures_total_ = total;
  if (quiet_) return;
  if (live_) {
    redraw();
    return;
  }
  // A log line at the start, when a further tenth is done and at the end: at most 11 lines
  // however many figures there are.
  if (total == 0) return;
  const std::size_t tenth = done * 10 / total;
  if (done != 0 && done != total && tenth <= figures_logged_) return;
  figures_logged_ = tenth;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - figures_start_).count();
  write_line("[figures] " + std::to_string(done) + "/" + std::to_string(total) + ", " + timing(seconds, done, total));
}

void Progress::redraw() {
  std::ostringstream line;
  if (figures_total_ > 0) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - figures_start_).count();
    line << "figures " << figures_done_ << "/" << figures_total_ << "  " << timing(seconds, figures_done_, figures_total_);
  } else {
    std::size_t completed = 0;
    for (const auto& s : stages_) {
      line << s << " " << done_[s] << "/" << total_ << "  ";
      completed += done_[s];
    }
    line << timing(elapsed(), completed, stages_.size() * total_);
  }
  std::cerr << "\r\033[K" << line.str() << std::flush;
}

void Progress::message(const std::string& text) {
  const std::lock_guard lock(mutex_);
  if (live_) std::cerr << "\r\033[K";
  write_line(text);
  if (live_) redraw();
}

void Progress::finish() {
  const std::lock_guard lock(mutex_);
  if (live_) std::cerr << '\n';
}

}  // namespace gp
