// Quantities read by name out of an artifact, for golden regression.
#include "io/artifact_values.hpp"

#include <gtest/gtest.h>

#include "io/state_file.hpp"
#include "test_support.hpp"

namespace triax::io {
namespace {

using testing::error_of;

class ArtifactValuesTest : public testing::FreshDirTest {
 protected:
  std::string artifact() {
    const std::string path = file("a.h5");
    ArtifactWriter w(path, Provenance{"test", "v", "{}", {}});
    w.set_attribute("/", "void_ratio", 0.65);
    w.set_attribute("/", "steps", 12);
    w.set_attribute("/", "stage", "pack");
    w.write_doubles("/history/strain", {2, 2}, {0.0, 0.1, 0.2, 0.3}, "1");
    w.write_int32s("/counts", {3}, {1, 2, 3}, "1");
    w.create_group("/eq10");
    w.set_attribute("/eq10", "A", 1.25);
    w.set_attribute("/history/strain", "peak", 0.3);
    w.commit();
    return path;
  }
};

TEST_F(ArtifactValuesTest, ReadsRootAttributesDatasetsAndObjectAttributes) {
  const std::string a = artifact();
  EXPECT_EQ(read_quantity(a, "void_ratio"), std::vector<double>{0.65});
  EXPECT_EQ(read_quantity(a, "steps"), std::vector<double>{12.0});  // integers convert
  EXPECT_EQ(read_quantity(a, "/history/strain"), (std::vector<double>{0.0, 0.1, 0.2, 0.3}));  // row-major
  EXPECT_EQ(read_quantity(a, "/counts"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(read_quantity(a, "/eq10@A"), std::vector<double>{1.25});
  EXPECT_EQ(read_quantity(a, "/history/strain@peak"), std::vector<double>{0.3});
}

TEST_F(ArtifactValuesTest, AbsentOrNonNumericQuantitiesNameTheFileAndTheObject) {
  const std::string a = artifact();
  EXPECT_EQ(error_of([&] { read_quantity(a, "porosity"); }), a + ": quantity porosity: attribute porosity of / is missing");
  EXPECT_EQ(error_of([&] { read_quantity(a, "stage"); }),
            a + ": quantity stage: attribute stage of / holds strings, not numbers");
  EXPECT_EQ(error_of([&] { read_quantity(a, "/history/stress"); }),
            a + ": quantity /history/stress: /history/stress is missing");
  EXPECT_EQ(error_of([&] { read_quantity(a, "/history"); }),
            a + ": quantity /history: /history is a group, not a dataset");
  EXPECT_EQ(error_of([&] { read_quantity(a, "/eq10@B"); }), a + ": quantity /eq10@B: attribute B of /eq10 is missing");
  EXPECT_EQ(error_of([&] { read_quantity(a, "/eq10@"); }), a + ": quantity /eq10@: no attribute name after '@'");
  EXPECT_EQ(error_of([&] { read_quantity(file("none.h5"), "x"); }), file("none.h5") + ": no such file");
}

}  // namespace
}  // namespace triax::io
