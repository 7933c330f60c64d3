// The HTML report's page as a string: embedded data that cannot close its <script>, every
// placeholder filled, refusals; and the base64 it embeds scripts and meshes with.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "poise/error.hpp"
#include "poise/html_report.hpp"
#include "poise/rig.hpp"
#include "report/base64.hpp"

using namespace poise;

namespace {

struct Fixture {
  Rig rig = buildRig(landmarksFromSegments(SegmentLengths::standard(1.75)), 70.0);
  LinkTrajectory input{4, 1.0 / 60.0};
  HandOfGod hog;
  HtmlReportInput in;
  Fixture() {
    for (int t = 0; t < input.frames(); ++t)
      for (int l = 0; l < kLinkCount; ++l) input.pose(t, l) = {rig.links[l].rest_com, Eigen::Quaterniond::Identity()};
    hog.force_bw = {0.5, 0.25};
    in.title = "walk <1> & \"2\"";
    in.report_json = R"({"status":"solved","message":"</script><b>"})";
    in.rig = &rig;
    in.input = &input;
    in.input_hand_of_god = &hog;
    in.output_hand_of_god = &hog;
  }
};

}  // namespace

TEST(Base64, EncodesTheRfc4648Vectors) {
  EXPECT_EQ(base64Encode(""), "");
  EXPECT_EQ(base64Encode("f"), "Zg==");
  EXPECT_EQ(base64Encode("fo"), "Zm8=");
  EXPECT_EQ(base64Encode("foo"), "Zm9v");
  EXPECT_EQ(base64Encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64Encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64Encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64Encode(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(HtmlReport, FillsEveryPlaceholderAndKeepsTheDataInsideItsScript) {
  Fixture f;
  if (!htmlReportAvailable()) {
    EXPECT_THROW(htmlReport(f.in), Error);
    GTEST_SKIP() << "this build has no three.js (tools/setup.sh installs it)";
  }
  const std::string page = htmlReport(f.in);
  for (const char* placeholder : {"@TITLE@", "@IMPORTMAP@", "@DATA@", "@VIEWER@"})
    EXPECT_EQ(page.find(placeholder), std::string::npos) << placeholder;
  EXPECT_NE(page.find("<title>walk &lt;1&gt; &amp; &quot;2&quot; - Poise report</title>"), std::string::npos);
  // The report's "</script>" is written "<\/script>": the data element still ends where it should.
  const size_t data = page.find("id=\"poise-data\">");
  ASSERT_NE(data, std::string::npos);
  const size_t end = page.find("</script>", data);
  EXPECT_NE(page.find("<\\/script><b>", data), std::string::npos);
  EXPECT_LT(page.find("\"hand_of_god\":{\"first_frame\":1,\"input_bw\":[0.5,0.25]", data), end);
  EXPECT_LT(page.find("\"mesh\":null", data), end);
  EXPECT_NE(page.find("\"three\":\"data:text/javascript;base64,"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);
}

TEST(HtmlReport, RefusesAMissingInputAndTheUsersInputFile) {
  Fixture f;
  HtmlReportInput no_rig = f.in;
  no_rig.rig = nullptr;
  EXPECT_THROW(htmlReport(no_rig), Error);
  const std::filesystem::path dir = std::filesystem::path(POISE_TEST_OUT) / "html_report";
  std::filesystem::create_directories(dir);
  const std::string input = (dir / "clip.bvh").string();
  std::ofstream(input) << "HIERARCHY\n";
  try {
    writeHtmlReport(input, f.in, InputFiles(input));
    FAIL() << "wrote over the input";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::IoFailed);  // checked before the page is made
  }
  std::ifstream back(input);
  std::string first;
  std::getline(back, first);
  EXPECT_EQ(first, "HIERARCHY");
}
