#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "run/run_workflow.hpp"

namespace gp {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("greenpack-run-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(p);
  return p;
}

Workflow small_workflow(const std::string& extra_relax = "") {
  return parse_workflow_text(R"(name = "small"
[packing]
cells = 5
configs = { C2 = 25, C6 = 75 }
[ensemble]
realisations = 3
[relax]
)" + extra_relax + R"(
[perturb]
delta_d = [1e-4]
method = "linear"
[stress]
depths = [2.0, 3.0]
)",
                             "small.toml");
}

RunReport run_in(const std::filesystem::path& dir, const Workflow& w, std::size_t threads) {
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, threads);
  return run_workflow(w, {dir / "out", dir / "cache", true});
}

}  // namespace

TEST(Run, BitIdenticalForOneAndTwoThreads) {
  const auto a = scratch("t1"), b = scratch("t2");
  const RunReport one = run_in(a, small_workflow(), 1), two = run_in(b, small_workflow(), 2);
  ASSERT_EQ(one.failed, 0u);
  ASSERT_EQ(one.results.configs.size(), two.results.configs.size());
  for (std::size_t c = 0; c < one.results.configs.size(); ++c) {
    const ConfigSummary &x = one.results.configs[c], &y = two.results.configs[c];
    EXPECT_EQ(x.z.mean, y.z.mean);
    EXPECT_EQ(x.z.error, y.z.error);
    ASSERT_EQ(x.responses.size(), 1u);
    for (std::size_t k = 0; k < 2; ++k) {
      const auto &dx = x.responses[0].depths[k], &dy = y.responses[0].depths[k];
      ASSERT_EQ(dx.map.mean.value.size(), dy.map.mean.value.size());
      for (std::size_t i = 0; i < dx.map.mean.value.size(); ++i)
        if (!std::isnan(dx.map.mean.value[i])) {
          EXPECT_EQ(dx.map.mean.value[i], dy.map.mean.value[i]);
        }
      EXPECT_EQ(dx.cut.value, dy.cut.value);
      EXPECT_EQ(dx.double_peaked, dy.double_peaked);
      EXPECT_LE(dx.double_peaked, 3u);  // counts realisations
    }
  }
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

TEST(Run, ASecondRunReusesEveryStoredStage) {
  const auto dir = scratch("cache");
  const RunReport first = run_in(dir, small_workflow(), 2);
  EXPECT_EQ(first.outcomes.at("relax").at("computed"), 6u);
  const RunReport second = run_in(dir, small_workflow(), 2);
  EXPECT_EQ(second.outcomes.at("relax").at("cached"), 6u);
  EXPECT_EQ(second.outcomes.at("perturb").at("cached"), 6u);
  EXPECT_EQ(second.outcomes.at("relax").count("computed"), 0u);
  EXPECT_EQ(second.results.configs[1].z.mean, first.results.configs[1].z.mean);
  EXPECT_EQ(second.results.configs[1].responses[0].depths[1].cut.value,
            first.results.configs[1].responses[0].depths[1].cut.value);
  // Another workflow with the same packings but another delta_d reuses the packings only.
  Workflow other = small_workflow();
  other.response.delta_d = {1e-3};
  const RunReport third = run_in(dir, other, 2);
  EXPECT_EQ(third.outcomes.at("relax").at("cached"), 6u);
  EXPECT_EQ(third.outcomes.at("perturb").at("computed"), 6u);
  std::filesystem::remove_all(dir);
}

TEST(Run, AFailingRealisationDoesNotStopTheOthers) {
  // The perfect crystal (FCC) is in equilibrium from the start; the defected ones cannot
  // relax in 3 steps and fail, each named with its stage, config and realisation index.
  Workflow w = parse_workflow_text(R"(name = "fail"
[packing]
cells = 4
configs = { FCC = 0, C = 20 }
[ensemble]
realisations = 2
[relax]
max_steps = 3
[perturb]
delta_d = 1e-4
[stress]
depths = [2.0]
)",
                                   "fail.toml");
  const auto dir = scratch("fail");
  const RunReport r = run_in(dir, w, 2);
  EXPECT_EQ(r.failed, 2u);
  ASSERT_EQ(r.results.failures.size(), 2u);
  EXPECT_NE(r.results.failures[0].find("relax (C, realisation 0)"), std::string::npos) << r.results.failures[0];
  EXPECT_NE(r.results.failures[0].find("did not converge"), std::string::npos);
  EXPECT_EQ(r.results.configs[0].realisations_ok, 2u);
  EXPECT_EQ(r.results.configs[0].responses.size(), 1u);
  EXPECT_EQ(r.results.configs[1].realisations_failed, 2u);
  std::filesystem::remove_all(dir);
}

TEST(Run, KilledAndResumedEqualsUninterrupted) {
  const auto dir = scratch("kill");
  std::filesystem::create_directories(dir);
  const auto wf = dir / "w.toml";
  std::ofstream(wf) << R"(name = "kill"
[packing]
cells = 9
configs = { C2 = 180 }
[ensemble]
realisations = 6
[perturb]
delta_d = 1e-4
[stress]
depths = [2.0, 3.0]
)";
  auto start = [&](const std::filesystem::path& out) {
    const std::string cache = (out.parent_path() / "cache").string();
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::execl(GREENPACK_BINARY, GREENPACK_BINARY, "--threads", "2", "run", wf.c_str(), "--out", out.c_str(), "--cache",
              cache.c_str(), "--quiet", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    return pid;
  };
  auto wait_status = [](pid_t pid) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
  };
  // Kill -9 as soon as the first packing is stored.
  const pid_t victim = start(dir / "a" / "out");
  const auto cache = dir / "a" / "cache";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  auto stored = [&] {
    std::size_t n = 0;
    if (std::filesystem::exists(cache))
      for (const auto& e : std::filesystem::directory_iterator(cache)) n += e.path().extension() == ".h5";
    return n;
  };
  while (stored() == 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(victim, SIGKILL);
  const int killed = wait_status(victim);
  ASSERT_TRUE(WIFSIGNALED(killed)) << "the run finished before it could be killed";
  const std::size_t before = stored();
  EXPECT_LT(before, 12u);  // some, not all, stages were stored
  ASSERT_EQ(WEXITSTATUS(wait_status(start(dir / "a" / "out"))), 0);  // resume
  ASSERT_EQ(WEXITSTATUS(wait_status(start(dir / "b" / "out"))), 0);  // uninterrupted
  auto load = [](const std::filesystem::path& p) {
    nlohmann::json j = nlohmann::json::parse(std::ifstream(p));
    for (auto& c : j["configs"]) {
      c.erase("relax_seconds");
      for (auto& r : c["responses"]) r.erase("solver_seconds");
    }
    return j["configs"];
  };
  EXPECT_EQ(load(dir / "a" / "out" / "summary.json"), load(dir / "b" / "out" / "summary.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace gp
