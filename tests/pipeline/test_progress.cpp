// Progress as a log (stderr is not a terminal under ctest): realisations named by
// configuration and index, the elapsed time on every line, and the figure phase in a bounded
// number of lines.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <sstream>

#include "run/progress.hpp"

namespace gp {
namespace {

// Runs `body` with std::cerr captured.
template <class Body>
std::string captured(Body body) {
  std::ostringstream text;
  std::streambuf* old = std::cerr.rdbuf(text.rdbuf());
  body();
  std::cerr.rdbuf(old);
  return text.str();
}

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(Progress, LogLinesNameTheRealisationAndTheElapsedTime) {
  ASSERT_FALSE(::isatty(STDERR_FILENO)) << "run under ctest, not a terminal";
  const std::string log = captured([] {
    Progress p({"relax", "perturb"}, 4, false);
    p.done("relax", "C2, realisation 3", "computed", 0.25);
    p.finish();
  });
  EXPECT_EQ(log, "[relax] C2, realisation 3: computed (0.25 s), 1/4, elapsed 0 s\n");
}

TEST(Progress, TheFigurePhaseLogsAtMostElevenLines) {
  const std::string log = captured([] {
    Progress p({}, 0, false);
    for (std::size_t done = 0; done <= 617; ++done) p.figures(done, 617);
    p.finish();
  });
  EXPECT_LE(lines(log), 11u) << log;
  EXPECT_EQ(log.rfind("[figures] 0/617, elapsed", 0), 0u) << log;
  EXPECT_NE(log.find("[figures] 617/617, elapsed"), std::string::npos) << log;
  EXPECT_NE(log.find("ETA"), std::string::npos) << log;  // the lines in between estimate the rest
  EXPECT_EQ(captured([] {
              Progress quiet({}, 0, true);
              quiet.figures(1, 2);
            }),
            "");
}

}  // namespace gp
