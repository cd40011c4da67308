// The one CSV reader (io/csv.hpp) and the readers built on it: quoting, comments, a UTF-8
// byte-order mark (issue 13 item 15: spreadsheets write one; every reader rejected it).
#include <gtest/gtest.h>

#include <string>

#include "glidekit/core/error.hpp"
#include "glidekit/io/csv.hpp"
#include "glidekit/io/current_reader.hpp"
#include "glidekit/io/profile_readers.hpp"

namespace glidekit::io {
namespace {

const std::string kBom = "\xEF\xBB\xBF";

std::string csv_error_of(const std::string& text) {
  try {
    CsvLines c(text, "t.csv");
    while (c.next()) {
    }
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Csv, QuotedFieldsHoldCommasAndDoubledQuotes) {
  const std::string text = "# comment\n\n a , \"b, c\" ,\"say \"\"hi\"\"\",\r\nx,y,z,w\n";
  CsvLines c(text, "t.csv");
  ASSERT_TRUE(c.next());
  EXPECT_EQ(c.number(), 3);
  const auto& f = c.fields();
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].value, "a");
  EXPECT_EQ(f[1].value, "b, c");
  EXPECT_EQ(f[2].value, "say \"hi\"");
  EXPECT_EQ(f[3].value, "");
  EXPECT_EQ(f[0].column, 2);  // the line's leading blank counts
  EXPECT_EQ(f[1].column, 5);
  EXPECT_EQ(f[1].raw, " \"b, c\" ");
  ASSERT_TRUE(c.next());
  EXPECT_EQ(c.where(), "t.csv:4");
  EXPECT_FALSE(c.next());
}

TEST(Csv, QuotingErrorsNameLineAndColumn) {
  EXPECT_EQ(csv_error_of("a,\"open\n"),
            "t.csv:1:3: unterminated quoted field (a quoted field must close on its line)");
  EXPECT_EQ(csv_error_of("a\n\"x\"y,2\n"),
            "t.csv:2:4: expected a comma after the closing quote, "
            "found 'y'");
}

TEST(Csv, ByteOrderMarkIsIgnored) {
  const std::string text = kBom + "depth_m,x\n1,2\n";  // the reader's text outlives it
  CsvLines c(text, "t.csv");
  ASSERT_TRUE(c.next());
  EXPECT_EQ(c.fields()[0].value, "depth_m");
  EXPECT_EQ(c.fields()[0].column, 1);
  EXPECT_EQ(c.number(), 1);
  // A mark anywhere else is data.
  const std::string inner = "a" + kBom;
  EXPECT_EQ(skip_bom(inner), inner);
  const std::string marked = kBom + "x";
  EXPECT_EQ(skip_bom(marked), "x");
}

TEST(Csv, ProfileAndCurrentCsvWithAByteOrderMark) {
  const ocean::ProfileLevels lv = parse_profile_csv(
      kBom + "depth_m,temperature_c,salinity_psu\n0,20,34\n100,10,34.5\n", "p.csv");
  ASSERT_EQ(lv.z.size(), 2u);
  EXPECT_DOUBLE_EQ(lv.temperature_c[1], 10.0);
  const CurrentProfileTable t =
      parse_current_profile_csv(kBom + "depth_m,east_m_s,north_m_s\n0,0.1,0.2\n50,0,0\n", "c.csv");
  ASSERT_EQ(t.depth_m.size(), 2u);
  EXPECT_DOUBLE_EQ(t.north_m_s[0], 0.2);
}

TEST(Csv, ProfileCsvTakesQuotedHeadersAndValues) {
  const ocean::ProfileLevels lv = parse_profile_csv(
      "\"depth_m\",\"temperature_c\",salinity_psu\n\"0\",20,34\n100,10,34.5\n", "p.csv");
  ASSERT_EQ(lv.z.size(), 2u);
  EXPECT_DOUBLE_EQ(lv.z[0], 0.0);
}

}  // namespace
}  // namespace glidekit::io
