#pragma once
// report.html beside a report.md: one self-contained page that opens offline in any browser.
// The Markdown is rendered by md4c (GitHub's dialect: tables), the figures it shows are
// inlined as data: URIs, the headings get a table of contents, claims show ✔ and ✘ in colour,
// and a page that would pass kMaxReportBytes keeps its later figures as links and says so.

#include <cstddef>
#include <string>

namespace cdpr::studies {

/// The largest report.html written with every figure inlined, bytes (20 MB).
constexpr std::size_t kMaxReportBytes = 20u * 1000u * 1000u;

/// The page of the Markdown text `markdown`, whose images are paths relative to `dir`.
/// `max_bytes`: the inlined figures' budget (a test passes a small one).
std::string report_html(const std::string& markdown, const std::string& dir, const std::string& title,
                        std::size_t max_bytes = kMaxReportBytes);

/// Writes DIR/report.html from DIR/report.md; false when there is no report.md.
bool write_report_html(const std::string& dir);

/// Every report.md under `root` (the folder and its subfolders) as its report.html; how many.
int write_report_htmls(const std::string& root);

}  // namespace cdpr::studies
