// The command line as a user meets it: exit codes and messages of the real binary.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct CommandResult {
  int status;
  std::string output;  // stdout and stderr
};

CommandResult run(const std::string& args) {
  const std::string cmd = std::string(GREENPACK_BINARY) + " " + args + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int raw = ::pclose(pipe);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out};
}

}  // namespace

TEST(Cli, PackingPrintsTheRequiredJsonKeys) {
  const CommandResult r = run("--threads 2 packing --cells 3 --remove 5 --seed 7 --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  for (const char* key : {"N", "L", "phi", "z", "z_nr", "rattlers", "f_av", "max_force", "energy",
                          "iterations", "force_evals", "seconds"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["N"], 103);
  EXPECT_LT(j["max_force"].get<double>(), 1e-13);
}

TEST(Cli, BadValuesExitTwoWithAMessage) {
  for (const char* args : {"packing --phi 1.5", "packing --phi 0", "packing --cells 2 --remove 32",
                           "packing --f-tol -1", "packing --cells x", "packing --bogus",
                           "--threads -1 packing", "nonsense"}) {
    const CommandResult r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_FALSE(r.output.empty()) << args;
  }
}

TEST(Cli, NonConvergenceExitsOneNamingTheStage) {
  const CommandResult r = run("packing --cells 3 --remove 5 --max-steps 3");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("relax ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did not converge"), std::string::npos) << r.output;
}

TEST(Cli, InspectShowsAFileAndRejectsOthers) {
  const std::string dir = ::testing::TempDir();
  const std::string packing = dir + "/inspect-packing.h5";
  ASSERT_EQ(run("packing --cells 3 --remove 5 --out " + packing).status, 0);
  const CommandResult r = run("inspect " + packing);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("@format = \"greenpack-packing/1\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("positions [103 x 3]"), std::string::npos) << r.output;
  EXPECT_EQ(run("inspect " + dir + "/missing.h5").status, 2);
}

TEST(Cli, RunRejectsABadWorkflowNamingFileLineAndKey) {
  const std::string wf = ::testing::TempDir() + "/bad-workflow.toml";
  FILE* f = std::fopen(wf.c_str(), "w");
  std::fputs("name = \"bad\"\n[packing]\ncells = 4\nphi = 2.0\nconfigs = { C = 1 }\n", f);
  std::fclose(f);
  const CommandResult r = run("run " + wf + " --out " + ::testing::TempDir() + "/bad-out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(wf + ":4:7: packing.phi"), std::string::npos) << r.output;
}

TEST(Cli, RespondTakesAnAccuracyPresetAndExplicitFlagsWin) {
  const std::string packing = ::testing::TempDir() + "/respond-accuracy.h5";
  ASSERT_EQ(run("packing --cells 4 --remove 12 --seed 3 --out " + packing).status, 0);
  auto iterations = [&](const std::string& flags) {
    const CommandResult r = run("respond " + packing + " --depths 1.5 --json " + flags);
    EXPECT_EQ(r.status, 0) << flags << "\n" << r.output;
    return nlohmann::json::parse(r.output)["runs"][0]["iterations"].get<int>();
  };
  const int plain = iterations("");                  // --cg-tol 1e-10
  const int preset = iterations("--accuracy fast");  // CG to the preset's looser residual
  EXPECT_LT(preset, plain);
  EXPECT_EQ(iterations("--accuracy fast --cg-tol 1e-10"), plain);
  const CommandResult bad = run("respond " + packing + " --accuracy exact");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("--accuracy"), std::string::npos) << bad.output;
}

TEST(Cli, RunRejectsAnUnknownAccuracyPreset) {
  const CommandResult r = run("run " + std::string(GREENPACK_SOURCE_DIR) + "/workflows/quick.toml --accuracy exact --out " +
                              ::testing::TempDir() + "/accuracy-out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--accuracy"), std::string::npos) << r.output;
}
