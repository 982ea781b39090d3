#include "studies/output/html_report.hpp"

#include <fmt/format.h>
#include <md4c-html.h>

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <filesystem>
#include <cmath>
#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include "studies/output/gnuplot.hpp"

namespace cdpr::studies {

namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string base64(const std::string& bytes) {
  using namespace boost::archive::iterators;
  using Encoder = base64_from_binary<transform_width<std::string::const_iterator, 6, 8>>;
  std::string out(Encoder(bytes.begin()), Encoder(bytes.end()));
  out.append((3 - bytes.size() % 3) % 3, '=');
  return out;
}

std::string markdown_to_html(const std::string& markdown) {
  std::string html;
  const auto append = [](const MD_CHAR* text, MD_SIZE size, void* out) { static_cast<std::string*>(out)->append(text, size); };
  if (md_html(markdown.data(), static_cast<MD_SIZE>(markdown.size()), append, &html, MD_DIALECT_GITHUB, 0) != 0) {
    throw std::invalid_argument("report.md could not be rendered as HTML");
  }
  return html;
}

// "Pose error along the path" -> "pose-error-along-the-path", unique within the page.
std::string anchor(const std::string& text, std::vector<std::string>* used) {
  std::string id;
  for (const char c : std::regex_replace(text, std::regex("<[^>]*>"), "")) {
    if (std::isalnum(static_cast<unsigned char>(c))) id += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!id.empty() && id.back() != '-') id += '-';
  }
  while (!id.empty() && id.back() == '-') id.pop_back();
  std::string unique = id.empty() ? "section" : id;
  for (int n = 2; std::find(used->begin(), used->end(), unique) != used->end(); ++n) unique = fmt::format("{}-{}", id, n);
  used->push_back(unique);
  return unique;
}

// `html` with every match of `pattern` replaced by replace(match), in order.
template <typename Replace>
std::string replace_each(const std::string& html, const std::regex& pattern, Replace replace) {
  std::string out;
  auto last = html.cbegin();
  for (std::sregex_iterator it(html.begin(), html.end(), pattern), end; it != end; ++it) {
    out.append(last, (*it)[0].first);
    out += replace(*it);
    last = (*it)[0].second;
  }
  out.append(last, html.cend());
  return out;
}

// Ids on the h2 and h3 headings, and the table of contents that links them.
std::string with_contents(const std::string& html, std::string* contents) {
  static const std::regex heading("<h([23])>(.*?)</h\\1>");
  std::vector<std::string> used;
  return replace_each(html, heading, [&](const std::smatch& m) {
    const std::string id = anchor(m[2], &used);
    *contents += fmt::format("<li class=\"h{}\"><a href=\"#{}\">{}</a></li>\n", m[1].str(), id, m[2].str());
    return fmt::format("<h{0} id=\"{1}\">{2}</h{0}>", m[1].str(), id, m[2].str());
  });
}

// Every <img src="relative.png"> as a data: URI while the budget lasts; later ones stay links.
std::string with_inlined_figures(const std::string& html, const std::string& dir, std::size_t budget, int* linked) {
  static const std::regex image("<img src=\"([^\":]+\\.(png|svg))\"");
  std::size_t used = 0;
  return replace_each(html, image, [&](const std::smatch& m) {
    const fs::path file = fs::path(dir) / m[1].str();
    const std::string bytes = fs::exists(file) ? read_bytes(file) : std::string();
    const std::size_t size = 4 * (bytes.size() + 2) / 3;
    if (bytes.empty() || used + size > budget) {
      *linked += !bytes.empty();
      return m[0].str();
    }
    used += size;
    return fmt::format("<img src=\"data:image/{};base64,{}\"", m[2].str() == "svg" ? "svg+xml" : "png", base64(bytes));
  });
}

// Figures the report only links to (a PNG beside it): each link goes to the figure, and every
// linked figure is shown in a "Figures" section at the end, so that the page holds them all.
std::string with_linked_figures(const std::string& html, const std::string& dir) {
  static const std::regex link("<a href=\"([^\":#]+\\.png)\">");
  std::vector<std::string> figures;
  std::string out = replace_each(html, link, [&](const std::smatch& m) {
    if (!fs::exists(fs::path(dir) / m[1].str())) return m[0].str();
    auto at = std::find(figures.begin(), figures.end(), m[1].str());
    if (at == figures.end()) at = figures.insert(figures.end(), m[1].str());
    return fmt::format("<a href=\"#figure-{}\">", at - figures.begin() + 1);
  });
  if (figures.empty()) return out;
  out += "<h2>Figures</h2>\n";
  for (std::size_t k = 0; k < figures.size(); ++k) {
    out += fmt::format("<figure id=\"figure-{0}\"><img src=\"{1}\" alt=\"{1}\"><figcaption>{0}. {1}</figcaption></figure>\n",
                       k + 1, figures[k]);
  }
  return out;
}

// ✔ and ✘ in colour, so that the claims read at a glance.
std::string with_marks(std::string html) {
  html = std::regex_replace(html, std::regex("✔"), "<span class=\"holds\">✔</span>");
  return std::regex_replace(html, std::regex("✘"), "<span class=\"fails\">✘</span>");
}

// A relative difference from the paper's value of at least this, %, is highlighted.
constexpr double kHighlightedDifference = 5.0;

// Table cells of a relative difference ("+10.9 %", "-21.5 %") of kHighlightedDifference or
// more get the class "differs": the numbers that differ from the paper's stand out.
std::string with_differences(const std::string& html) {
  static const std::regex cell("<td>([+-]?[0-9]+(\\.[0-9]+)?) %</td>");
  return replace_each(html, cell, [](const std::smatch& m) {
    const bool differs = std::abs(std::stod(m[1].str())) >= kHighlightedDifference;
    return differs ? "<td class=\"differs\">" + m[1].str() + " %</td>" : m[0].str();
  });
}

// The 3-D view beside the report (cdpr view's page, self-contained), in the page itself: an
// iframe of its text, so that report.html still needs no other file.
std::string embedded_view(const std::string& page) {
  std::string escaped;
  escaped.reserve(page.size() + page.size() / 8);
  for (const char c : page) {
    if (c == '&') escaped += "&amp;";
    else if (c == '"') escaped += "&quot;";
    else escaped += c;
  }
  return "<h2>The robot in 3-D</h2>\n<p>Drag to rotate, scroll to zoom, click a node for its CSV row (also as "
         "<a href=\"view.html\">view.html</a>).</p>\n<iframe class=\"view\" title=\"the robot in 3-D\" srcdoc=\"" + escaped +
         "\"></iframe>\n";
}

constexpr const char* kStyle = R"css(
body { font-family: system-ui, sans-serif; max-width: 72rem; margin: 2rem auto; padding: 0 1rem; line-height: 1.45; color: #222; }
nav { border: 1px solid #ddd; background: #fafafa; padding: 0.5rem 1rem; margin-bottom: 1.5rem; }
nav li.h3 { margin-left: 1.5rem; font-size: 0.92em; }
table { border-collapse: collapse; margin: 1rem 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.25rem 0.5rem; text-align: left; }
tr:nth-child(even) td { background: #f6f6f6; }
img { max-width: 100%; }
figure { margin: 1.5rem 0; } figcaption { font-size: 0.85em; color: #555; }
code { background: #f2f2f2; padding: 0 0.2rem; }
.holds { color: #17803d; font-weight: bold; }
.fails { color: #c0262d; font-weight: bold; }
tr:has(.fails) td { background: #fde8e8; }
td.differs { background: #fff0c2; font-weight: bold; }
iframe.view { width: 100%; height: 36rem; border: 1px solid #ccc; }
.note { background: #fff6d6; border: 1px solid #e8d48b; padding: 0.5rem 1rem; }
)css";

}  // namespace

std::string report_html(const std::string& markdown, const std::string& dir, const std::string& title, std::size_t max_bytes) {
  std::string contents;
  int linked = 0;
  std::string body = with_differences(
      with_marks(with_inlined_figures(with_contents(with_linked_figures(markdown_to_html(markdown), dir), &contents), dir,
                                      max_bytes, &linked)));
  const std::string note =
      linked == 0 ? ""
                  : fmt::format("<p class=\"note\">{} figure{} left as {} to the PNG files beside this page, to keep it "
                                "under {:g} MB.</p>\n",
                                linked, linked == 1 ? " is" : "s are", linked == 1 ? "a link" : "links", max_bytes / 1e6);
  // The contents after the title, when there is one.
  const std::string nav = contents.empty() ? "" : "<nav><strong>Contents</strong>\n<ul>\n" + contents + "</ul></nav>\n";
  const std::size_t title_end = body.find("</h1>");
  const std::string view = fs::exists(fs::path(dir) / "view.html") ? embedded_view(read_bytes(fs::path(dir) / "view.html")) : "";
  if (title_end != std::string::npos) body.insert(title_end + 5, "\n" + note + nav + view);
  else body.insert(0, note + nav + view);
  return fmt::format("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{}</style>\n"
                     "</head>\n<body>\n{}</body>\n</html>\n",
                     title, kStyle, body);
}

bool write_report_html(const std::string& dir) {
  wait_for_figures();  // the figures it inlines
  const fs::path md = fs::path(dir) / "report.md";
  if (!fs::exists(md)) return false;
  const std::string markdown = read_bytes(md);
  std::smatch first;
  const std::string title = std::regex_search(markdown, first, std::regex("^# (.*)")) ? first[1].str() : "cdpr report";
  std::ofstream(fs::path(dir) / "report.html") << report_html(markdown, dir, title);
  return true;
}

int write_report_htmls(const std::string& root) {
  int written = 0;
  if (!fs::is_directory(root)) return 0;
  written += write_report_html(root);
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(root)) {
    if (e.is_directory() && e.path().filename() != ".checkpoint") written += write_report_html(e.path().string());
  }
  return written;
}

}  // namespace cdpr::studies
