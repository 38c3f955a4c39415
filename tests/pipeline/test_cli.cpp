// The command line as a user meets it: exit codes and messages of the real binary.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "workflow/accuracy.hpp"
#include "workflow/parameters.hpp"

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
                           "packing --f-tol -1", "packing --f-tol nan", "packing --cells x", "packing --bogus",
                           "packing --seed -1", "packing --out ''", "--threads -1 packing", "--hessian free packing",
                           "packing --hessian", "nonsense"}) {
    const CommandResult r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_FALSE(r.output.empty()) << args;
  }
}

TEST(Cli, TheLbfgsHandOverIsAFlagWithItsRange) {
  const CommandResult r = run("--threads 2 packing --cells 3 --remove 5 --seed 7 --lbfgs-below inf --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["iterations"], 0) << "FIRE ran although L-BFGS was asked for from the start";
  EXPECT_GT(j["lbfgs_steps"].get<int>(), 0);
  EXPECT_LT(j["max_force"].get<double>(), 1e-13);
  const auto fire = nlohmann::json::parse(run("--threads 2 packing --cells 3 --remove 5 --seed 7 --json").output);
  EXPECT_EQ(fire["lbfgs_steps"], 0);  // the default is FIRE alone
  for (const char* value : {"-1", "nan", "x"}) {
    const CommandResult bad = run(std::string("packing --cells 3 --lbfgs-below ") + value);
    EXPECT_EQ(bad.status, 2) << value << "\n" << bad.output;
    EXPECT_NE(bad.output.find("--lbfgs-below"), std::string::npos) << bad.output;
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

TEST(Cli, RespondTakesTheAccuracyPresetOfRunAndExplicitFlagsWin) {
  const std::string packing = ::testing::TempDir() + "/respond-accuracy.h5";
  ASSERT_EQ(run("packing --cells 4 --remove 12 --seed 3 --out " + packing).status, 0);
  auto solve = [&](const std::string& flags) {
    const CommandResult r = run("respond " + packing + " --depths 1.5 --json " + flags);
    EXPECT_EQ(r.status, 0) << flags << "\n" << r.output;
    return nlohmann::json::parse(r.output)["runs"][0];
  };
  // No flag: the default preset, the same rule as a workflow's (cg_tol 1e-5).
  const auto plain = solve("");
  EXPECT_LT(plain["residual"].get<double>(), gp::accuracy_preset("default")->cg_tol);
  EXPECT_GT(plain["residual"].get<double>(), 1e-10);  // not the old command-only default
  EXPECT_EQ(solve("--accuracy default")["iterations"], plain["iterations"]);
  EXPECT_EQ(solve("--cg-tol 1e-5")["iterations"], plain["iterations"]);
  const auto reference = solve("--accuracy reference");
  EXPECT_GT(reference["iterations"].get<int>(), plain["iterations"].get<int>());
  EXPECT_EQ(solve("--accuracy reference --cg-tol 1e-5")["iterations"], plain["iterations"]);
  const CommandResult bad = run("respond " + packing + " --accuracy exact");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("--accuracy"), std::string::npos) << bad.output;
}

TEST(Cli, GlobalOptionsWorkAfterTheSubcommand) {
  const CommandResult r = run("packing --cells 3 --remove 5 --json --threads 2 --hessian matrix-free");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(run("packing --cells 3 --remove 5 --threads -1").status, 2);
  const CommandResult wf = run("run " + std::string(GREENPACK_SOURCE_DIR) + "/workflows/quick.toml --threads 2 --set " +
                               "packing.phi=2 --out " + ::testing::TempDir() + "/threads-out");
  EXPECT_EQ(wf.status, 2) << wf.output;
  EXPECT_NE(wf.output.find("--set packing.phi"), std::string::npos) << wf.output;  // parsed up to the workflow
}

TEST(Cli, ListsAreOneCommaSeparatedArgument) {
  const std::string packing = ::testing::TempDir() + "/respond-lists.h5";
  ASSERT_EQ(run("packing --cells 4 --remove 12 --seed 3 --out " + packing).status, 0);
  const CommandResult one = run("respond --delta-d 1e-4 " + packing + " --depths 1.5 --json");
  ASSERT_EQ(one.status, 0) << one.output;  // the file after the list is kept
  EXPECT_EQ(nlohmann::json::parse(one.output)["runs"].size(), 1u);
  const CommandResult two = run("respond --delta-d 1e-4,1e-3 " + packing + " --depths 1.5,2 --json");
  ASSERT_EQ(two.status, 0) << two.output;
  const auto j = nlohmann::json::parse(two.output);
  ASSERT_EQ(j["runs"].size(), 2u);
  EXPECT_EQ(j["runs"][1]["delta_d"].get<double>(), 1e-3);
  EXPECT_EQ(j["runs"][0]["depths"].size(), 2u);
  // --set takes one assignment each time; the workflow after it is kept.
  const CommandResult set = run("run --set packing.phi=2 " + std::string(GREENPACK_SOURCE_DIR) + "/workflows/quick.toml");
  EXPECT_EQ(set.status, 2) << set.output;
  EXPECT_NE(set.output.find("packing.phi: = 2 must lie in"), std::string::npos) << set.output;
}

TEST(Cli, HelpListsEveryOptionWithItsDefault) {
  for (const auto& [command, mask] : {std::pair<std::string, unsigned>{"packing", gp::packing_command},
                                      {"respond", gp::respond_command}, {"run", gp::run_command}}) {
    const CommandResult r = run(command + " --help");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("--threads"), std::string::npos) << command;
    for (const gp::ParameterSpec& p : gp::parameters()) {
      if (!(p.commands & mask)) continue;
      const auto at = r.output.find("  " + std::string(p.flag) + " ");
      ASSERT_NE(at, std::string::npos) << command << " " << p.flag << "\n" << r.output;
      const std::string entry = r.output.substr(at, r.output.find("\n  -", at + 1) - at);  // up to the next option
      if (!p.unit.empty()) {
        EXPECT_NE(entry.find(std::string(1, '(').append(p.unit)), std::string::npos) << entry;
      }
      const bool has_default = p.type != gp::ParameterType::boolean && p.fallback.kind != gp::ParameterDefault::Kind::rule;
      if (has_default) {
        EXPECT_TRUE(std::regex_search(entry, std::regex("^  " + std::string(p.flag) + " [A-Z]+=\\S"))) << entry;
      }
      if (p.fallback.kind == gp::ParameterDefault::Kind::preset) {
        EXPECT_NE(entry.find("preset"), std::string::npos) << entry;
      }
    }
  }
  EXPECT_NE(run("run --help").output.find("--cache"), std::string::npos);
  EXPECT_NE(run("inspect --help").output.find("--depth"), std::string::npos);
}

TEST(Cli, RespondShowsThePackingsOwnLawAsTheDefault) {
  // respond keeps the law the packing is an equilibrium of unless --law is given; packing
  // makes a new one with the table's default.
  EXPECT_NE(run("respond --help").output.find("--law CHOICE=the packing's own"), std::string::npos);
  EXPECT_NE(run("packing --help").output.find("--law CHOICE=hooke"), std::string::npos);
}

TEST(Cli, RunRejectsAnUnknownAccuracyPreset) {
  const CommandResult r = run("run " + std::string(GREENPACK_SOURCE_DIR) + "/workflows/quick.toml --accuracy exact --out " +
                              ::testing::TempDir() + "/accuracy-out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--accuracy"), std::string::npos) << r.output;
}
