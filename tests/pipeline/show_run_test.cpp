// `triax show`: from one run to everything that made it, recursively.
#include "pipeline/show_run.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "runner_test_support.hpp"

namespace triax::pipeline::testing {
namespace {

class ShowRunTest : public RunnerTest {
 protected:
  std::string shown(const std::string& id) {
    std::ostringstream out;
    EXPECT_EQ(show_run(plan_, Workspace{store_root(), lookup()}, id, out), 0);
    return out.str();
  }
};

TEST_F(ShowRunTest, NamesEveryInputRecursivelyWithItsOutputFilesAndConfig) {
  run();
  const std::string text = shown("fit");
  EXPECT_TRUE(contains(text, "fit  fresh\n")) << text;
  for (const char* line : {"\n    shear[p=100]  fresh\n", "\n    shear[p=200]  fresh\n", "\n        consolidate  fresh\n",
                           "\n            pack  fresh\n", "program:  triax-fake-stage, version ",
                           "(the hash its reader's provenance recorded)", "files:    ", "value: 5", "value: 3"})
    EXPECT_TRUE(contains(text, line)) << line << "\n" << text;
  // consolidate is read by both shears: shown in full once.
  EXPECT_TRUE(contains(text, "(shown above)")) << text;
  for (const RunStatus& s : statuses()) {
    if (s.id == "other") {
      EXPECT_FALSE(contains(text, s.key.key)) << "not an input of fit";
      continue;
    }
    EXPECT_TRUE(contains(text, "key:      " + s.key.key + "\n")) << s.id << "\n" << text;
    EXPECT_TRUE(contains(text, store().output_path(s.key.key) + " (data hash " + s.output_hash + ")")) << s.id;
  }
}

TEST_F(ShowRunTest, ARunNotYetRunShowsWhatThePipelineFileAsksFor) {
  const std::string text = shown("consolidate");
  EXPECT_TRUE(contains(text, "consolidate  waits for pack\n")) << text;
  EXPECT_TRUE(contains(text, "(not run: what the pipeline file asks for)")) << text;
  EXPECT_TRUE(contains(text, "value: 2")) << text;
  EXPECT_TRUE(contains(text, "\n    pack  missing\n")) << text;
}

TEST_F(ShowRunTest, AnUnknownRunIdIsRefusedNamingTheFile) {
  std::ostringstream out;
  try {
    show_run(plan_, Workspace{store_root(), lookup()}, "shear[p=300]", out);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), plan_.file + ": no run shear[p=300]")) << e.what();
  }
}

}  // namespace
}  // namespace triax::pipeline::testing
