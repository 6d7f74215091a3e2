// Starting programs (core/process): the one fork/exec, tried on /bin/sh.
#include "core/process.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace triax::core {
namespace {

namespace fs = std::filesystem;

ChildSetup shell(const std::string& script) {
  ChildSetup setup;
  setup.program = "/bin/sh";
  setup.arguments = {"-c", script};
  return setup;
}

TEST(ProcessTest, ACapturedRunGetsItsInputAndKeepsItsTwoStreamsApart) {
  const CapturedRun run = run_captured(shell("cat; echo to-err >&2; exit 3"), "from stdin\n", false);
  EXPECT_EQ(run.out, "from stdin\n");
  EXPECT_EQ(run.err, "to-err\n");
  EXPECT_EQ(run.exit.exit_code, 3);
  EXPECT_EQ(run.exit.how, "exit 3");
}

TEST(ProcessTest, MergedStreamsKeepTheOrderTheyWereWrittenInAndTheLimitCutsThem) {
  const CapturedRun run = run_captured(shell("echo one; echo two >&2; echo three"), "", true);
  EXPECT_EQ(run.out, "one\ntwo\nthree\n");
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run_captured(shell("echo 0123456789"), "", true, 4).out, "0123");
}

TEST(ProcessTest, AKilledChildCountsAs128PlusItsSignal) {
  const CapturedRun run = run_captured(shell("kill -9 $$"), "", true);
  EXPECT_EQ(run.exit.exit_code, 128 + 9);
  EXPECT_EQ(run.exit.how, "killed by signal 9");
}

TEST(ProcessTest, AChildThatCannotStartSaysWhyAndExits127) {
  ChildSetup missing_dir = shell("true");
  missing_dir.working_directory = "/nonexistent/triax-process-test";
  missing_dir.directory_role = "the figure directory";
  const CapturedRun a = run_captured(missing_dir, "", true);
  EXPECT_EQ(a.exit.exit_code, 127);
  EXPECT_EQ(a.out, "triax: cannot enter the figure directory\n");

  ChildSetup missing_program;
  missing_program.program = "/nonexistent/program";
  const CapturedRun b = run_captured(missing_program, "", true);
  EXPECT_EQ(b.exit.exit_code, 127);
  EXPECT_NE(b.out.find("triax: cannot execute the program: No such file or directory"), std::string::npos) << b.out;
}

TEST(ProcessTest, SpawnRunsInItsDirectoryAndWritesItsOutputFile) {
  const fs::path dir = fs::temp_directory_path() / ("triax-process-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ChildSetup setup = shell("pwd; echo to-err >&2; cat");  // stdin is /dev/null: cat ends at once
  setup.working_directory = dir.string();
  setup.output_path = (dir / "log.txt").string();
  const pid_t pid = spawn(setup, -1, -1, -1);
  EXPECT_EQ(wait_for(pid, "sh").exit_code, 0);
  std::ifstream log(dir / "log.txt");
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_EQ(text.str(), fs::canonical(dir).string() + "\nto-err\n");
  fs::remove_all(dir);
}

TEST(ProcessTest, PathSearchFollowsPathInOrderAndTakesOnlyExecutables) {
  const fs::path dir = fs::temp_directory_path() / ("triax-path-test-" + std::to_string(::getpid()));
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  std::ofstream(dir / "a" / "tool") << "not executable\n";
  std::ofstream(dir / "b" / "tool") << "#!/bin/sh\n";
  fs::permissions(dir / "b" / "tool", fs::perms::owner_all);
  const char* saved = std::getenv("PATH");
  const std::string old = saved ? saved : "";
  ::setenv("PATH", ((dir / "a").string() + "::" + (dir / "b").string()).c_str(), 1);
  EXPECT_EQ(path_directories(), (std::vector<std::string>{(dir / "a").string(), ".", (dir / "b").string()}));
  EXPECT_EQ(find_on_path("tool"), (dir / "b" / "tool").string());
  EXPECT_EQ(find_on_path("no-such-tool-anywhere"), std::nullopt);
  ::setenv("PATH", old.c_str(), 1);
  fs::remove_all(dir);
}

TEST(ProcessTest, ASearchedProgramIsFoundOnPath) {
  ChildSetup setup;
  setup.program = "sh";
  setup.arguments = {"-c", "echo found"};
  setup.search_path = true;
  EXPECT_EQ(run_captured(setup, "", true).out, "found\n");
}

}  // namespace
}  // namespace triax::core
