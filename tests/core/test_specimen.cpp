// Specimen files: the Dazhou data parse; every kind of bad input gets a message naming the file,
// line, field, value and valid range.
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/specimen.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace ccnbd;

namespace
{
const std::string header = "specimen,R_mm,B_mm,alpha0,alpha1,alphaB,Pmax_N,Ymin_isrm\n";
const std::string good   = "C-8,36.9,30.50,0.241,0.727,0.827,5448.4,0.949\n";

// The message of the InputError that parsing `text` throws ("" if none).
std::string error_of(const std::string& text)
{
  try
  {
    parse_specimens(text, "bad.csv");
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}

std::string row_with(const std::string& field_value_pairs_csv)
{
  return "# test data\n" + header + field_value_pairs_csv + "\n";
}
} // namespace

TEST(Specimen, ReadsTheDazhouFile)
{
  const auto set = read_specimens(CCNBD_SOURCE_DIR "/data/dazhou-ccnbd.csv");
  ASSERT_EQ(set.specimens.size(), 4u);
  EXPECT_EQ(set.ymin_methods, (std::vector<std::string>{"isrm", "wang2013"}));
  EXPECT_EQ(set.kic_methods, (std::vector<std::string>{"isrm", "wang2013", "g_method"}));
  const auto& c8 = set.specimens[1];
  EXPECT_EQ(c8.name, "C-8");
  EXPECT_DOUBLE_EQ(c8.R, 36.9e-3);
  EXPECT_DOUBLE_EQ(c8.B, 30.50e-3);
  EXPECT_DOUBLE_EQ(c8.alpha0, 0.241);
  EXPECT_DOUBLE_EQ(c8.Pmax, 5448.4);
  EXPECT_DOUBLE_EQ(c8.ymin.at("wang2013"), 1.091);
  EXPECT_DOUBLE_EQ(c8.kic_published.at("g_method"), 0.61e6);
  EXPECT_EQ(c8.source_line, 12);
  bool names_source = false;
  for (const auto& c : set.comments)
    names_source = names_source || c.find("Source:") != std::string::npos;
  EXPECT_TRUE(names_source) << "the data file must name its source";
}

TEST(Specimen, AcceptsAGoodRow) { EXPECT_EQ(error_of(header + good), ""); }

TEST(Specimen, RejectsZeroOrNegativeRadius)
{
  const auto e = error_of(row_with("C-8,0,30.50,0.241,0.727,0.827,5448.4,0.949"));
  EXPECT_NE(e.find("bad.csv:3"), std::string::npos) << e;
  EXPECT_NE(e.find("'R_mm'"), std::string::npos) << e;
  EXPECT_NE(e.find("value 0 "), std::string::npos) << e;
  EXPECT_NE(e.find("(0, inf) mm"), std::string::npos) << e;
  const auto n = error_of(row_with("C-8,-36.9,30.50,0.241,0.727,0.827,5448.4,0.949"));
  EXPECT_NE(n.find("'R_mm': value -36.9 is out of range"), std::string::npos) << n;
}

TEST(Specimen, RejectsZeroOrNegativeThickness)
{
  const auto e = error_of(row_with("C-8,36.9,-1,0.241,0.727,0.827,5448.4,0.949"));
  EXPECT_NE(e.find("bad.csv:3: field 'B_mm': value -1 is out of range (valid range (0, inf) mm)"),
            std::string::npos)
    << e;
  EXPECT_NE(error_of(row_with("C-8,36.9,0,0.241,0.727,0.827,5448.4,0.949")).find("'B_mm'"),
            std::string::npos);
}

TEST(Specimen, RejectsAlpha0NotBelowAlpha1)
{
  const auto e = error_of(row_with("C-8,36.9,30.50,0.727,0.727,0.827,5448.4,0.949"));
  EXPECT_NE(e.find("bad.csv:3: field 'alpha0': value 0.727 must be smaller than alpha1 = 0.727"),
            std::string::npos)
    << e;
  EXPECT_NE(e.find("valid range (0, alpha1)"), std::string::npos) << e;
}

TEST(Specimen, RejectsAlpha1AtOrAboveOne)
{
  const auto e = error_of(row_with("C-8,36.9,30.50,0.241,1.0,0.827,5448.4,0.949"));
  EXPECT_NE(e.find("field 'alpha1': value 1.0 is out of range (valid range (0, 1) -)"),
            std::string::npos)
    << e;
}

TEST(Specimen, RejectsNonPositiveAlphaB)
{
  const auto e = error_of(row_with("C-8,36.9,30.50,0.241,0.727,0,5448.4,0.949"));
  EXPECT_NE(e.find("field 'alphaB': value 0 is out of range (valid range (0, inf) -)"),
            std::string::npos)
    << e;
}

TEST(Specimen, RejectsAlphaBInconsistentWithBOverR)
{
  const auto e = error_of(row_with("C-8,36.9,30.50,0.241,0.727,0.9,5448.4,0.949"));
  EXPECT_NE(e.find("field 'alphaB': value 0.9 disagrees with B_mm/R_mm = 0.8265"),
            std::string::npos)
    << e;
}

TEST(Specimen, RejectsNonNumericText)
{
  const auto e = error_of(row_with("C-8,36.9,thirty,0.241,0.727,0.827,5448.4,0.949"));
  EXPECT_NE(e.find("bad.csv:3: field 'B_mm': value 'thirty' is not a finite number (valid range "
                   "(0, inf) mm)"),
            std::string::npos)
    << e;
}

TEST(Specimen, RejectsNaN)
{
  const auto e = error_of(row_with("C-8,36.9,30.50,0.241,0.727,0.827,nan,0.949"));
  EXPECT_NE(e.find("field 'Pmax_N': value 'nan' is not a finite number (valid range (0, inf) N)"),
            std::string::npos)
    << e;
  const auto y = error_of(row_with("C-8,36.9,30.50,0.241,0.727,0.827,5448.4,NaN"));
  EXPECT_NE(y.find("field 'Ymin_isrm': value 'NaN' is not a finite number (valid range (0, 10)"),
            std::string::npos)
    << y;
}

TEST(Specimen, RejectsMissingColumn)
{
  const auto e = error_of("specimen,R_mm,B_mm,alpha0,alpha1,Pmax_N\nC-8,36.9,30.5,0.24,0.72,5448\n");
  EXPECT_NE(e.find("bad.csv:1: missing column 'alphaB' in the header"), std::string::npos) << e;
}

TEST(Specimen, RejectsUnknownColumn)
{
  const auto e = error_of("specimen,R_mm,B_mm,alpha0,alpha1,alphaB,Pmax_N,colour\n"
                          "C-8,36.9,30.50,0.241,0.727,0.827,5448.4,red\n");
  EXPECT_NE(e.find("bad.csv:1: unknown column 'colour' (valid: specimen, R_mm"), std::string::npos)
    << e;
}

TEST(Specimen, RejectsWrongFieldCountDuplicatesAndEmptyFiles)
{
  EXPECT_NE(error_of(header + "C-8,36.9,30.50\n").find("bad.csv:2: row has 3 fields but the header"),
            std::string::npos);
  EXPECT_NE(error_of(header + good + good).find("bad.csv:3: field 'specimen': value 'C-8' appears "
                                                "twice"),
            std::string::npos);
  EXPECT_NE(error_of("# only a comment\n").find("no header line"), std::string::npos);
  EXPECT_NE(error_of(header).find("no specimen rows"), std::string::npos);
  EXPECT_NE(error_of("specimen,R_mm,R_mm\n").find("column 'R_mm' appears twice"),
            std::string::npos);
}

TEST(Specimen, MissingFileIsAnInputError)
{
  EXPECT_THROW(read_specimens("/nonexistent/specimens.csv"), InputError);
}
