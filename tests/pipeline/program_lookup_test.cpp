// Program lookup (pipeline/program_lookup.hpp): beside the runner first,
// and a missing program names where it was looked for.
#include <gtest/gtest.h>

#include "runner_test_support.hpp"

namespace triax::pipeline::testing {
namespace {

class ProgramLookupTest : public RunnerTest {};

TEST_F(ProgramLookupTest, ProgramsAreFoundBesideTheRunnerFirstAndNotFoundNamesWhereItLooked) {
  // The test binary and triax-fake-stage are both in the build's bin/.
  const ProgramLookup beside = ProgramLookup::beside_executable_then_path();
  EXPECT_EQ(beside.find("triax-fake-stage"), fs::path(TRIAX_FAKE_STAGE).lexically_normal().string());
  EXPECT_EQ(lookup().find("triax-fake-stage"), (dir_ / "bin" / "triax-fake-stage").string());
  const ProgramLookup two({file("a"), file("b")});
  EXPECT_EQ(io::testing::error_of([&] { two.find("triax-shear"); }),
            "program triax-shear not found (looked in " + file("a") + ", " + file("b") +
                "); build it, or install every program into one bin/ with cmake --install");
}

}  // namespace
}  // namespace triax::pipeline::testing
