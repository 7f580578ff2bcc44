// The report's document model: markdown and HTML of the same blocks; HTML
// colours a cell by its verdict mark, never by what its text says.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "report/document.h"

namespace {

using namespace drumseg::report;
using drumseg::analysis::Verdict;

TEST(ReportDocument, CellsAreStyledByTheirMarkNotTheirText) {
  Document doc;
  doc.table({"run", "verdict"}, {{"a", Cell("agree", mark_of(Verdict::agree))},
                                 {"agreed wording", "disagree is only a word here"},
                                 {"c", Cell("no convection measured", mark_of(Verdict::no_convection_measured))},
                                 {"d", Cell("window too short", mark_of(Verdict::window_too_short))}});
  const std::string html = doc.html(".", "t");
  EXPECT_NE(html.find("<td class=\"agree\">agree</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>disagree is only a word here</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"none\">no convection measured</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>window too short</td>"), std::string::npos);
  EXPECT_EQ(html.find("class=\"disagree\""), std::string::npos);
}

TEST(ReportDocument, MarkdownTableEscapesPipesAndMarkupAndHtmlEscapesMarkup) {
  Document doc;
  doc.h2("Runs");
  doc.table({"a|b"}, {{"x < y & \"z\""}});
  doc.note("Magnitudes: as measured");
  const std::string md = doc.markdown();
  EXPECT_NE(md.find("## Runs\n\n| a\\|b |\n| --- |\n| x < y & \"z\" |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("Magnitudes: as measured\n\n"), std::string::npos);
  const std::string html = doc.html(".", "t");
  EXPECT_NE(html.find("<td>x &lt; y &amp; &quot;z&quot;</td>"), std::string::npos);
  EXPECT_NE(html.find("<p class=\"note\">Magnitudes: as measured</p>"), std::string::npos);
}

// A run named to inject: markup in it is shown as text, and its newlines
// cannot open a heading, a list or a table row of their own.
TEST(ReportDocument, ARunNameCannotInjectMarkupOrLinesIntoMarkdown) {
  const std::string name = "x<img src=x onerror=alert(1)>\n# pwned\n| a | b |";
  Document doc;
  doc.h3(name);
  doc.para("run " + name);
  doc.list({name});
  doc.table({"run"}, {{name}});
  doc.figure("figures/f.png", name, "");
  const std::string md = doc.markdown();
  EXPECT_EQ(md.find("<img"), std::string::npos) << md;
  EXPECT_EQ(md.find("\n# pwned"), std::string::npos) << md;
  EXPECT_EQ(md.find("\n| a"), std::string::npos) << md;
  EXPECT_NE(md.find("### x&lt;img src=x onerror=alert(1)> # pwned | a | b |\n\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| x&lt;img src=x onerror=alert(1)> # pwned \\| a \\| b \\| |"), std::string::npos) << md;
  Document links;
  links.list({"# x [y](javascript:alert(1)) ```", "run [0, 1] with `code`"});
  EXPECT_EQ(links.markdown(), "- \\# x [y\\](javascript:alert(1)) \\```\n- run [0, 1] with `code`\n\n");
  Document entities;
  entities.para("&lt;script&gt; &#60;b&#62; </p> <!-- x -->");
  EXPECT_EQ(entities.markdown(), "&amp;lt;script&amp;gt; &amp;#60;b&amp;#62; &lt;/p> &lt;!-- x -->\n\n");
}

TEST(ReportDocument, ACellImageIsLinkedInMarkdownAndEmbeddedInHtml) {
  const auto dir = std::filesystem::temp_directory_path() / ("report_doc_img_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "figures");
  { std::ofstream(dir / "figures" / "p.png", std::ios::binary) << "abc"; }  // base64 "YWJj"
  Document doc;
  doc.table({"run"}, {{Cell::with_image("figures/p.png", "bne")}});
  EXPECT_NE(doc.markdown().find("| ![](figures/p.png) bne |"), std::string::npos);
  const std::string html = doc.html(dir, "t");
  EXPECT_NE(html.find("<img class=\"thumb\" alt=\"bne\" src=\"data:image/png;base64,YWJj\">bne</td>"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(ReportDocument, Base64OfTheRfc4648Examples) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}

}  // namespace
