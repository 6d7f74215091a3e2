// The text outputs beside artifacts: atomic writes, sibling names, CSV
// tables and the XDMF description ParaView reads.
#include "io/text_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "io/xdmf.hpp"
#include "test_support.hpp"

namespace triax::io {
namespace {

class TextFileTest : public testing::FreshDirTest {};

std::string text_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(TextFileTest, WritesThroughATemporaryNameAndReplaces) {
  const std::string path = file("table.csv");
  write_text_atomically(path, "a\n");
  write_text_atomically(path, "b,c\n1,2\n");
  EXPECT_EQ(text_of(path), "b,c\n1,2\n");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left
  EXPECT_THROW(write_text_atomically(file("missing/dir/x.csv"), "x"), std::runtime_error);
}

TEST(TextFile, SiblingPathReplacesTheH5Extension) {
  EXPECT_EQ(sibling_path("out/micro.h5", ".summary.csv"), "out/micro.summary.csv");
  EXPECT_EQ(sibling_path("out/micro", ".xdmf"), "out/micro.xdmf");
  EXPECT_EQ(sibling_path("a.h5.bak", ".yaml"), "a.h5.bak.yaml");
}

TEST(TextFile, CsvTableChecksRowsAndFormatsNumbers) {
  CsvTable t;
  t.columns = {"group", "x"};
  t.add_row({"/a", csv_number(0.1)});
  t.add_row({"/b", csv_number(std::numeric_limits<double>::quiet_NaN())});
  EXPECT_THROW(t.add_row({"/c"}), std::invalid_argument);
  EXPECT_EQ(t.text(), "group,x\n/a,0.1\n/b,nan\n");
  EXPECT_EQ(csv_number(1.0 / 3.0), "0.3333333333");
  EXPECT_EQ(csv_number(1e5), "100000");
}

TEST(TextFile, CsvLinesSplitAtCommasTrimmed) {
  EXPECT_EQ(split_csv_line(" a, b ,c\r"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(split_csv_line("1,,2,"), (std::vector<std::string>{"1", "", "2", ""}));  // a trailing empty cell kept
  EXPECT_EQ(split_csv_line(""), std::vector<std::string>{});
}

TEST(TextFile, XmlEscapingCoversMarkupAndQuotes) {
  EXPECT_EQ(xml_escaped(R"(a<b & "c">)"), "a&lt;b &amp; &quot;c&quot;&gt;");
  EXPECT_EQ(xml_escaped("σ_c = 10 kPa"), "σ_c = 10 kPa");
}

TEST(Xdmf, PointCloudsReferTheirDatasetsWithTypesAndShapes) {
  const std::string x = xdmf_collection(
      "micro.h5",
      {{"0/peak", "/states/0/peak", 12, std::nullopt, {{"coordination", "particles/coordination", XdmfNumber::int32, 1}}}});
  EXPECT_NE(x.find("<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"12\"/>"), std::string::npos) << x;
  EXPECT_NE(x.find("Dimensions=\"12 3\" Format=\"HDF\" NumberType=\"Float\" Precision=\"8\">micro.h5:/states/0/peak/particles/position<"),
            std::string::npos) << x;
  EXPECT_NE(x.find("NumberType=\"Int\" Precision=\"4\">micro.h5:/states/0/peak/particles/coordination<"), std::string::npos);
  EXPECT_EQ(x.rfind("</Xdmf>\n"), x.size() - 8);
}

}  // namespace
}  // namespace triax::io
