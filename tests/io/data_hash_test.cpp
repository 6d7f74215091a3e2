// data_hash: what an artifact says, without the commit that wrote it.
// Equal data under another program_version hash equal (their bytes do
// not); any changed value, attribute, shape or name hashes unequal; a file
// that is not HDF5 hashes as its bytes.
#include "io/data_hash.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "core/hash.hpp"
#include "io/artifact_file.hpp"
#include "test_support.hpp"

namespace triax::io {
namespace {

using testing::error_of;

struct Content {
  std::string version = "v1-0-gabc";
  std::string parameters = "pack: {pressure_kpa: 10}\n";
  std::vector<std::vector<double>> rows = {{0.0, 1.5}, {200.0, 1.25}};
  double void_ratio = 0.639;
  std::string stage = "pack";
  std::string table = "/convergence";
};

class DataHash : public testing::FreshDirTest {
 protected:
  std::string write(const std::string& name, const Content& c) {
    const std::string path = file(name);
    ArtifactWriter w(path, Provenance{"triax-pack", c.version, c.parameters, {"0123456789abcdef"}});
    w.write_table(c.table, {"step", "void_ratio"}, c.rows, {"1", "1"});
    w.set_attribute("/", "void_ratio", c.void_ratio);
    w.set_attribute("/", "stage", c.stage);
    w.commit();
    return path;
  }
};

TEST_F(DataHash, AnotherCommitWithTheSameDataHashesEqual) {
  Content other;
  other.version = "v2-7-gdef-dirty";
  const std::string a = write("a.h5", Content{}), b = write("b.h5", other);
  EXPECT_NE(core::file_hash(a), core::file_hash(b));  // the commit id is in the bytes
  EXPECT_EQ(data_hash(a), data_hash(b));
  EXPECT_EQ(data_hash(a), data_hash(a));
  EXPECT_EQ(data_hash(a).size(), 16u);
}

TEST_F(DataHash, EveryChangeOfWhatItSaysHashesUnequal) {
  const std::string base = data_hash(write("base.h5", Content{}));
  std::vector<Content> changed(6);
  changed[0].rows[1][1] = std::nextafter(1.25, 2.0);  // one ulp of one table value
  changed[1].rows.pop_back();                          // a shape
  changed[2].void_ratio = 0.64;                        // a numeric attribute
  changed[3].stage = "shear";                          // a string attribute
  changed[4].parameters += "seed: 2\n";               // provenance that changes results
  changed[5].table = "/convergence_";                  // a name
  for (std::size_t k = 0; k < changed.size(); ++k)
    EXPECT_NE(data_hash(write("changed" + std::to_string(k) + ".h5", changed[k])), base) << "change " << k;
}

TEST_F(DataHash, AFileThatIsNotHdf5HashesAsItsBytes) {
  std::ofstream(file("spheres.csv")) << "x,y,z,r\n0,0,0,1e-4\n";
  EXPECT_EQ(data_hash(file("spheres.csv")), core::file_hash(file("spheres.csv")));
  EXPECT_NE(error_of([&] { data_hash(file("absent.h5")); }).find(file("absent.h5")), std::string::npos);
}

}  // namespace
}  // namespace triax::io
