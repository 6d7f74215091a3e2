// Reading peaks: the CSV (any column order, extra columns, blank lines),
// shear artifacts (root attributes, Pa to kPa), telling them apart by the
// HDF5 signature, the errors that name file, line and column; and the
// grouping by fines content.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "../io/test_support.hpp"
#include "core/input_error.hpp"
#include "fit/fines_groups.hpp"
#include "fit/peaks.hpp"
#include "io/artifact_file.hpp"
#include "synthetic_peaks.hpp"

namespace triax::fit {
namespace {

using io::testing::error_of;

class Peaks : public io::testing::FreshDirTest {
 protected:
  std::string csv(const std::string& name, const std::string& text) {
    const std::string path = file(name);
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::string shear_artifact(const std::string& name, double fines, double pressure_kpa, double peak,
                             const std::string& stage = "shear") {
    return testing::write_shear_artifact(file(name), fines, pressure_kpa, peak, stage);
  }
};

TEST_F(Peaks, CsvColumnsInAnyOrderWithExtraColumnsAndBlankLines) {
  const std::string path = csv("p.csv",
                               "test, confining_pressure_kpa ,peak_stress_ratio,fines_content,note\r\n"
                               "a,100,1.25,0.1,x\r\n"
                               "\n"
                               "b,200,1.3,0.1,\n"
                               "   \n");
  const std::vector<Peak> peaks = read_peaks(path, 3);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_EQ(peaks[0].fines_content, 0.1);
  EXPECT_EQ(peaks[0].confining_pressure_kpa, 100.0);
  EXPECT_EQ(peaks[0].peak_stress_ratio, 1.25);
  EXPECT_EQ(peaks[1].confining_pressure_kpa, 200.0);
  EXPECT_EQ(peaks[1].input, 3u);
  // By place, not path (fit.h5 keeps it); line numbers count the blank line.
  EXPECT_EQ(peaks[1].source, "--in[3] line 4");
}

TEST_F(Peaks, CsvErrorsNameFileLineAndColumn) {
  const std::string header = "fines_content,confining_pressure_kpa,peak_stress_ratio\n";
  const std::string nan = csv("nan.csv", header + "0.1,100,1.2\n0.1,200,nan\n");
  EXPECT_EQ(error_of([&] { read_peaks(nan, 0); }),
            nan + ":3: column peak_stress_ratio = 'nan' is not a finite number");
  const std::string inf = csv("inf.csv", header + "0.1,inf,1.2\n");
  EXPECT_EQ(error_of([&] { read_peaks(inf, 0); }),
            inf + ":2: column confining_pressure_kpa = 'inf' is not a finite number");
  const std::string huge = csv("huge.csv", header + "0.1,1e999,1.2\n");
  EXPECT_NE(error_of([&] { read_peaks(huge, 0); }).find(":2: column confining_pressure_kpa = '1e999'"),
            std::string::npos);
  const std::string word = csv("word.csv", header + "0.1,100,high\n");
  EXPECT_NE(error_of([&] { read_peaks(word, 0); }).find("'high' is not a finite number"), std::string::npos);
  const std::string missing = csv("missing.csv", "fines_content,peak_stress_ratio\n0.1,1.2\n");
  EXPECT_NE(error_of([&] { read_peaks(missing, 0); }).find(missing + ":1: the header lacks the column confining_pressure_kpa"),
            std::string::npos);
  const std::string short_row = csv("short.csv", header + "0.1,100\n");
  EXPECT_NE(error_of([&] { read_peaks(short_row, 0); }).find(short_row + ":2: the column peak_stress_ratio is missing"),
            std::string::npos);
  const std::string empty = csv("empty.csv", "");
  EXPECT_NE(error_of([&] { read_peaks(empty, 0); }).find(empty + ": empty file"), std::string::npos);
  const std::string header_only = csv("header.csv", header);
  EXPECT_NE(error_of([&] { read_peaks(header_only, 0); }).find("no peaks after the header"), std::string::npos);
  const std::string twice = csv("twice.csv", "fines_content,fines_content,confining_pressure_kpa,peak_stress_ratio\n");
  EXPECT_NE(error_of([&] { read_peaks(twice, 0); }).find("names the column fines_content twice"), std::string::npos);
}

TEST_F(Peaks, CsvValuesOutsideTheirRangesAreRefusedWithTheRange) {
  const std::string header = "fines_content,confining_pressure_kpa,peak_stress_ratio\n";
  const std::string f = csv("f.csv", header + "1.2,100,1.2\n");
  EXPECT_EQ(error_of([&] { read_peaks(f, 0); }),
            f + ":2: fines_content = 1.2 is outside the allowed range [0, 1) (a fraction)");
  const std::string p = csv("p.csv", header + "0.1,0,1.2\n");
  EXPECT_EQ(error_of([&] { read_peaks(p, 0); }),
            p + ":2: confining_pressure_kpa = 0 is outside the allowed range (0, inf) kPa");
  const std::string eta = csv("eta.csv", header + "0.1,100,-1\n");
  EXPECT_EQ(error_of([&] { read_peaks(eta, 0); }),
            eta + ":2: peak_stress_ratio = -1 is outside the allowed range (0, 3) (q/p)");
}

TEST_F(Peaks, ShearArtifactGivesItsPeakInKpa) {
  const std::string path = shear_artifact("s.h5", 0.1987, 200, 1.33);
  const std::vector<Peak> peaks = read_peaks(path, 5);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_EQ(peaks[0].fines_content, 0.1987);
  EXPECT_DOUBLE_EQ(peaks[0].confining_pressure_kpa, 200.0);
  EXPECT_EQ(peaks[0].peak_stress_ratio, 1.33);
  EXPECT_EQ(peaks[0].input, 5u);
  EXPECT_EQ(peaks[0].source, "--in[5]");
}

TEST_F(Peaks, KindIsTheSignatureNotTheName) {
  // An HDF5 file named .csv is read as an artifact, a CSV named .h5 as a CSV.
  const std::string h5 = shear_artifact("looks_like.csv", 0.05, 50, 1.2);
  EXPECT_TRUE(is_hdf5_file(h5));
  EXPECT_EQ(read_peaks(h5, 0).at(0).confining_pressure_kpa, 50.0);
  const std::string text = csv("looks_like.h5", "fines_content,confining_pressure_kpa,peak_stress_ratio\n0,10,1.1\n");
  EXPECT_FALSE(is_hdf5_file(text));
  EXPECT_EQ(read_peaks(text, 0).at(0).confining_pressure_kpa, 10.0);
}

TEST_F(Peaks, NonShearArtifactsAreRefusedByName) {
  const std::string pack = shear_artifact("pack.h5", 0.05, 10, 1.0, "pack");
  EXPECT_EQ(error_of([&] { read_peaks(pack, 0); }),
            pack + ": a \"pack\" artifact, not a shear test (stage \"shear\", written by triax-shear)");
  const std::string bare = file("bare.h5");
  {
    io::ArtifactWriter writer(bare, io::Provenance{"peaks_test", "v0", "", {}});
    writer.commit();
  }
  EXPECT_NE(error_of([&] { read_peaks(bare, 0); }).find("no root attribute stage"), std::string::npos);
  const std::string no_peak = file("no_peak.h5");
  {
    io::ArtifactWriter writer(no_peak, io::Provenance{"peaks_test", "v0", "", {}});
    writer.set_attribute("/", "stage", "shear");
    writer.set_attribute("/", "fines_content", 0.1);
    writer.set_attribute("/", "confining_pressure", 1e5);
    writer.commit();
  }
  EXPECT_NE(error_of([&] { read_peaks(no_peak, 0); }).find("peak_stress_ratio"), std::string::npos);
  const std::string bad = shear_artifact("bad.h5", 0.05, -1e-3, 1.2);
  EXPECT_NE(error_of([&] { read_peaks(bad, 0); }).find("outside the allowed range (0, inf) kPa"), std::string::npos);
  EXPECT_NE(error_of([&] { read_peaks(file("absent.csv"), 0); }).find("no such file"), std::string::npos);
}

TEST(FinesGroups, MeasuredFinesContentsGroupWithinTheTolerance) {
  // Sorted by f_c, then sigma_c, ties in input order; a group spans at most
  // the tolerance from its smallest member.
  std::vector<Peak> peaks = {{0.2013, 100, 1.3, 0, "a"}, {0.0, 50, 1.1, 1, "b"}, {0.1987, 50, 1.2, 2, "c"},
                             {0.0, 50, 1.15, 3, "d"},    {0.215, 10, 1.0, 4, "e"}};
  const std::vector<Peak> sorted = sorted_peaks(peaks);
  ASSERT_EQ(sorted.size(), 5u);
  EXPECT_EQ(sorted[0].source, "b");
  EXPECT_EQ(sorted[1].source, "d");
  EXPECT_EQ(sorted[2].source, "c");
  EXPECT_EQ(sorted[3].source, "a");
  EXPECT_EQ(sorted[4].source, "e");
  const std::vector<FinesGroup> groups = group_by_fines_content(sorted, 0.01);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].members, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(groups[1].members, (std::vector<std::size_t>{2, 3}));
  EXPECT_DOUBLE_EQ(groups[1].fines_content, 0.2);
  EXPECT_EQ(groups[2].members, (std::vector<std::size_t>{4}));  // 0.215 - 0.1987 > 0.01
  EXPECT_EQ(group_by_fines_content(sorted, 0.0).size(), 4u);
}

}  // namespace
}  // namespace triax::fit
