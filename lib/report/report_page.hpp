#pragma once
// The report's one page, as Markdown (report.md: readable in a terminal,
// rendered by GitHub/GitLab) and HTML (report.html: open it in a browser),
// both from the same content. Figures are referenced by relative path
// (figures/<name>.svg), so the folder can be moved or archived whole.
#include <string>
#include <vector>

#include "report/figure.hpp"
#include "report/report_tables.hpp"

namespace triax::report {

struct ReportPage {
  std::string title;
  std::vector<std::string> summary;  // paragraphs before the tables
  std::vector<TextTable> tables;
  std::vector<Figure> figures;       // drawn into figures/<name>.{svg,png}
  std::vector<std::string> not_drawn;
};

std::string page_markdown(const ReportPage& page);
std::string page_html(const ReportPage& page);

}  // namespace triax::report
