// report.html: the Markdown rendered, the figures inlined while the budget lasts (then linked,
// with a note), a table of contents, claims and differences from the paper marked.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "studies/output/html_report.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

// The 8-byte PNG signature and a few bytes: enough for a data: URI to be checked.
void write_png(const std::string& path) {
  std::ofstream(path, std::ios::binary) << std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
}

const char* kMarkdown = R"(# A report

Intro.

## First part

| claim | value | difference |
|---|---|---|
| one | ✔ | +1.0 % |
| two | ✘ | -21.5 % |

![a figure](fig.png)

### A detail

## First part
)";

}  // namespace

TEST_CASE("report.html: tables, contents, marks, differences and inlined figures", "[studies][html]") {
  const test::TempDir dir;
  write_png(dir.file("fig.png"));
  const std::string html = studies::report_html(kMarkdown, dir.path().string(), "A report");
  CHECK_THAT(html, Contains("<title>A report</title>"));
  CHECK_THAT(html, Contains("<table>"));
  CHECK_THAT(html, Contains("<h2 id=\"first-part\">First part</h2>"));
  CHECK_THAT(html, Contains("<h2 id=\"first-part-2\">First part</h2>"));  // one id per heading
  CHECK_THAT(html, Contains("<a href=\"#a-detail\">A detail</a>"));
  CHECK_THAT(html, Contains("<span class=\"holds\">✔</span>"));
  CHECK_THAT(html, Contains("<span class=\"fails\">✘</span>"));
  CHECK_THAT(html, Contains("<td class=\"differs\">-21.5 %</td>"));
  CHECK_THAT(html, Contains("<td>+1.0 %</td>"));  // under 5 %: as it is
  CHECK_THAT(html, Contains("src=\"data:image/png;base64,iVBORw0KGgo"));  // the PNG signature, base64
  CHECK(html.find("fig.png") == std::string::npos);
  CHECK(html.find("<nav>") > html.find("</h1>"));  // the contents after the title
}

TEST_CASE("report.html: a figure the report only links to is shown at the end, the link going to it", "[studies][html]") {
  const test::TempDir dir;
  write_png(dir.file("map.png"));
  const std::string html = studies::report_html("# R\n\nSee [the map](map.png) and [it again](map.png), [no such](none.png).\n",
                                                dir.path().string(), "R");
  CHECK_THAT(html, Contains("<a href=\"#figure-1\">the map</a>"));
  CHECK_THAT(html, Contains("<a href=\"#figure-1\">it again</a>"));
  CHECK_THAT(html, Contains("<a href=\"none.png\">"));  // nothing to show: the link stays
  CHECK_THAT(html, Contains("<figure id=\"figure-1\"><img src=\"data:image/png;base64,"));
  CHECK(html.find("figure-2") == std::string::npos);
}

TEST_CASE("report.html: over the budget, figures stay links and the page says so", "[studies][html]") {
  const test::TempDir dir;
  write_png(dir.file("fig.png"));
  const std::string html = studies::report_html(kMarkdown, dir.path().string(), "A report", 10);
  CHECK_THAT(html, Contains("<img src=\"fig.png\""));
  CHECK_THAT(html, Contains("1 figure is left as a link") || Contains("1 figure is left as links"));
}

TEST_CASE("report.html: one beside every report.md of a folder and its subfolders", "[studies][html]") {
  const test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "sub" / "deeper");
  std::ofstream(dir.file("report.md")) << "# Top\n";
  std::ofstream((dir.path() / "sub" / "deeper" / "report.md").string()) << "# Deep\n";
  CHECK(studies::write_report_htmls(dir.path().string()) == 2);
  CHECK(std::filesystem::exists(dir.path() / "report.html"));
  CHECK(std::filesystem::exists(dir.path() / "sub" / "deeper" / "report.html"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "sub" / "report.html"));
}
