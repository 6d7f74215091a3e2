// The XDMF writer (io/xdmf.hpp) and the checker the stage tests trust
// (xdmf_check.hpp): a good file passes, and each kind of break is caught,
// so that an empty problem list means something.
#include "io/xdmf_check.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "io/state_file.hpp"
#include "io/xdmf.hpp"
#include "test_support.hpp"

namespace triax::io::testing {
namespace {

const Provenance kProvenance{"xdmf_check_test", "v0-test", "", {}};

class XdmfCheck : public FreshDirTest {
 protected:
  // Three particles in group /g and two segments (0,1), (1,2): the good
  // file's data; `pairs` replaces the connectivity.
  void write_h5(const std::vector<std::int32_t>& pairs = {0, 1, 1, 2}) {
    ArtifactWriter w(file("a.h5"), kProvenance);
    w.write_doubles("/g/particles/position", {3, 3}, {0, 0, 0, 1, 0, 0, 2, 0, 0}, "m");
    w.write_doubles("/g/particles/radius", {3}, {0.5, 0.5, 0.5}, "m");
    w.write_uint8s("/g/particles/fraction", {3}, {0, 1, 0}, "1");
    w.write_int32s("/g/contacts/pairs", {pairs.size() / 2, 2}, pairs, "1");
    w.write_doubles("/g/contacts/force", {pairs.size() / 2, 3}, std::vector<double>(3 * (pairs.size() / 2), 1.0), "N");
    w.commit();
  }
  std::vector<XdmfGrid> grids(std::uint64_t segments = 2) const {
    using N = XdmfNumber;
    return {{"p", "/g", 3, std::nullopt, {{"radius", "particles/radius", N::float64, 1}, {"fraction", "particles/fraction", N::uint8, 1}}},
            {"p lines", "/g", 3, XdmfSegments{"contacts/pairs", N::int32, segments},
             {{"force", "contacts/force", N::float64, 3}}}};
  }
  std::string good_text() const { return xdmf_collection("a.h5", grids()); }
  void write_xdmf(const std::string& text) {
    std::ofstream out(file("a.xdmf"), std::ios::binary);
    out << text;
  }
  std::vector<std::string> problems() const { return xdmf_problems(dir_ / "a.xdmf"); }
  // The good text with its first `from` replaced by `to`.
  std::string good_with(const std::string& from, const std::string& to) const {
    std::string t = good_text();
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? t : t.replace(at, from.size(), to);
  }
  void expect_one_problem_containing(const std::string& what) {
    const std::vector<std::string> p = problems();
    ASSERT_FALSE(p.empty()) << "no problem found; expected one about " << what;
    EXPECT_NE(xdmf_problem_text(p).find(what), std::string::npos) << xdmf_problem_text(p);
  }
};

TEST_F(XdmfCheck, TheWritersFilePasses) {
  write_h5();
  write_xdmf(good_text());
  EXPECT_TRUE(problems().empty()) << xdmf_problem_text(problems());
  // A point cloud and a Polyline of 2-node cells with per-cell data.
  const std::string t = good_text();
  EXPECT_NE(t.find(R"(TopologyType="Polyvertex" NumberOfElements="3")"), std::string::npos) << t;
  EXPECT_NE(t.find(R"(TopologyType="Polyline" NumberOfElements="2" NodesPerElement="2")"), std::string::npos) << t;
  EXPECT_NE(t.find(R"(AttributeType="Vector" Center="Cell")"), std::string::npos) << t;
  EXPECT_NE(t.find("a.h5:/g/contacts/pairs"), std::string::npos) << t;
}

TEST_F(XdmfCheck, AGridOfNoSegmentsIsLeftOutAndTheFileStaysValid) {
  write_h5({});
  const std::string t = xdmf_collection("a.h5", grids(0));
  EXPECT_EQ(t.find("p lines"), std::string::npos) << t;
  EXPECT_NE(t.find("Name=\"p\""), std::string::npos) << t;
  write_xdmf(t);
  EXPECT_TRUE(problems().empty()) << xdmf_problem_text(problems());
}

TEST_F(XdmfCheck, GroupRootJoinsWithOneSlash) {
  const std::string t = xdmf_collection("a.h5", {{"root", "/", 1, std::nullopt, {}}});
  EXPECT_NE(t.find("a.h5:/particles/position"), std::string::npos) << t;
}

TEST_F(XdmfCheck, AWrongDatasetPathIsAProblem) {
  write_h5();
  write_xdmf(good_with("a.h5:/g/particles/radius", "a.h5:/g/particles/radius_m"));
  expect_one_problem_containing("a.h5:/g/particles/radius_m: no such dataset");
}

TEST_F(XdmfCheck, AMissingFileIsAProblem) {
  write_h5();
  write_xdmf(good_with("a.h5:/g/particles/radius", "b.h5:/g/particles/radius"));
  expect_one_problem_containing("no such file");
}

TEST_F(XdmfCheck, WrongDimensionsAreAProblem) {
  write_h5();
  // The radius declared as 4 values: the dataset has 3.
  write_xdmf(good_with("Dimensions=\"3\" Format=\"HDF\" NumberType=\"Float\"",
                       "Dimensions=\"4\" Format=\"HDF\" NumberType=\"Float\""));
  expect_one_problem_containing("Dimensions [4] but the dataset is [3]");
}

TEST_F(XdmfCheck, AWrongNumberTypeIsAProblem) {
  write_h5();
  write_xdmf(good_with(R"(NumberType="UChar" Precision="1")", R"(NumberType="Int" Precision="4")"));
  expect_one_problem_containing("but the dataset is uint8");
}

TEST_F(XdmfCheck, TopologyDisagreeingWithItsConnectivityIsAProblem) {
  write_h5();
  write_xdmf(good_with("NumberOfElements=\"2\" NodesPerElement=\"2\"", "NumberOfElements=\"3\" NodesPerElement=\"2\""));
  expect_one_problem_containing("connectivity of Dimensions [2, 2] for NumberOfElements=\"3\"");
}

TEST_F(XdmfCheck, AConnectivityIndexOutsideThePointsIsAProblem) {
  write_h5({0, 1, 1, 3});  // particle 3 of 3
  write_xdmf(good_text());
  expect_one_problem_containing("connectivity entry 3 is 3, outside the 3 points");
}

TEST_F(XdmfCheck, AttributeRowsMustMatchTheirCentre) {
  write_h5();
  // The per-segment force declared per node: 2 rows for 3 points.
  write_xdmf(good_with("Center=\"Cell\"", "Center=\"Node\""));
  expect_one_problem_containing("2 rows for 3 points");
}

TEST_F(XdmfCheck, MalformedXmlIsAProblem) {
  write_h5();
  const std::vector<std::pair<std::string, std::string>> breaks = {
      {"</Geometry>", "</Geometri>"},                      // a mismatched tag
      {"</Domain>", ""},                                   // an unclosed tag
      {"GridType=\"Uniform\"", "GridType=Uniform"},        // an unquoted value
      {"<Domain>", "<Domain a=\"1\" a=\"2\">"},             // a duplicate attribute
      {"Name=\"p\"", "Name=\"p&q\""},                      // a bare ampersand
      {"</Xdmf>\n", "</Xdmf>\n<Xdmf/>\n"},                 // a second root
      {"<Topology TopologyType", "<Topology <TopologyType"},  // '<' inside a tag
  };
  for (const auto& [from, to] : breaks) {
    write_xdmf(good_with(from, to));
    const std::vector<std::string> p = problems();
    ASSERT_EQ(p.size(), 1u) << to << "\n" << xdmf_problem_text(p);
    EXPECT_NE(p[0].find("not well-formed XML: line "), std::string::npos) << to << ": " << p[0];
  }
}

TEST_F(XdmfCheck, CommentsDoctypeEntitiesAndInlineDataAreWellFormed) {
  write_h5();
  // What other writers put in (ParaView's own files carry a DOCTYPE), and
  // Format="XML" data checked by count.
  write_xdmf(
      "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<!-- a comment -->\n"
      "<Xdmf Version=\"2.0\"><Domain><Grid Name=\"a &amp; b &#x41;\">\n"
      "<Topology TopologyType=\"Polyline\" NumberOfElements=\"1\" NodesPerElement=\"2\">"
      "<DataItem Dimensions=\"1 2\" NumberType=\"Int\" Format=\"XML\">0 2</DataItem></Topology>\n"
      "<Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\"3 3\" Format=\"HDF\" NumberType=\"Float\" "
      "Precision=\"8\"><![CDATA[a.h5:/g/particles/position]]></DataItem></Geometry>\n"
      "</Grid></Domain></Xdmf>\n");
  EXPECT_TRUE(problems().empty()) << xdmf_problem_text(problems());
  // Inline connectivity is read too.
  write_xdmf(
      "<Xdmf><Domain><Grid><Topology TopologyType=\"Polyline\" NumberOfElements=\"1\" NodesPerElement=\"2\">"
      "<DataItem Dimensions=\"1 2\" Format=\"XML\">0 7</DataItem></Topology>"
      "<Geometry><DataItem Dimensions=\"3 3\" Format=\"HDF\" Precision=\"8\">a.h5:/g/particles/position</DataItem>"
      "</Geometry></Grid></Domain></Xdmf>");
  expect_one_problem_containing("is 7, outside the 3 points");
}

TEST_F(XdmfCheck, AnUnreadableFileIsOneProblem) {
  const std::vector<std::string> p = problems();  // a.xdmf was never written
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("cannot be read"), std::string::npos) << p[0];
}

}  // namespace
}  // namespace triax::io::testing
