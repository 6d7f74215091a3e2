#include "report/report_page.hpp"

#include <sstream>

#include "io/text_file.hpp"

namespace triax::report {
namespace {

// A Markdown table cell: a "|" would end the cell.
std::string escaped_cell(const std::string& s) {
  std::string out;
  for (const char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string page_markdown(const ReportPage& page) {
  std::ostringstream md;
  md << "# " << page.title << "\n\n";
  for (const std::string& p : page.summary) md << p << "\n\n";
  for (const TextTable& t : page.tables) {
    md << "## " << t.title << "\n\n|";
    for (const std::string& c : t.columns) md << " " << escaped_cell(c) << " |";
    md << "\n|";
    for (std::size_t i = 0; i < t.columns.size(); ++i) md << " --- |";
    md << "\n";
    for (const auto& row : t.rows) {
      md << "|";
      for (const std::string& c : row) md << " " << escaped_cell(c) << " |";
      md << "\n";
    }
    if (!t.note.empty()) md << "\n" << t.note << "\n";
    md << "\n";
  }
  md << "## Figures\n\n";
  for (const Figure& f : page.figures)
    md << "### " << f.title << "\n\n![" << f.title << "](figures/" << f.name << ".svg)\n\n"
       << f.caption << " ([PNG](figures/" << f.name << ".png), [gnuplot script](figures/" << f.name << ".gp))\n\n";
  if (!page.not_drawn.empty()) {
    md << "Not drawn:\n\n";
    for (const std::string& n : page.not_drawn) md << "- " << n << "\n";
    md << "\n";
  }
  return md.str();
}

std::string page_html(const ReportPage& page) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << io::xml_escaped(page.title)
    << "</title>\n<style>\n"
    << "body { font-family: sans-serif; max-width: 70em; margin: 2em auto; padding: 0 1em; color: #222; }\n"
    << "table { border-collapse: collapse; margin: 1em 0; }\n"
    << "th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; text-align: left; }\n"
    << "th { background: #eee; }\n"
    << "figure { margin: 2em 0; } figure img { max-width: 100%; }\n"
    << ".note { color: #555; font-size: 0.9em; }\n"
    << "</style>\n</head>\n<body>\n<h1>" << io::xml_escaped(page.title) << "</h1>\n";
  for (const std::string& p : page.summary) h << "<p>" << io::xml_escaped(p) << "</p>\n";
  for (const TextTable& t : page.tables) {
    h << "<h2>" << io::xml_escaped(t.title) << "</h2>\n<table>\n<tr>";
    for (const std::string& c : t.columns) h << "<th>" << io::xml_escaped(c) << "</th>";
    h << "</tr>\n";
    for (const auto& row : t.rows) {
      h << "<tr>";
      for (const std::string& c : row) h << "<td>" << io::xml_escaped(c) << "</td>";
      h << "</tr>\n";
    }
    h << "</table>\n";
    if (!t.note.empty()) h << "<p class=\"note\">" << io::xml_escaped(t.note) << "</p>\n";
  }
  h << "<h2>Figures</h2>\n";
  for (const Figure& f : page.figures) {
    const std::string stem = "figures/" + io::xml_escaped(f.name);
    h << "<figure id=\"" << io::xml_escaped(f.name) << "\">\n<img src=\"" << stem << ".svg\" alt=\""
      << io::xml_escaped(f.title) << "\">\n<figcaption><b>" << io::xml_escaped(f.title) << ".</b> " << io::xml_escaped(f.caption)
      << " (<a href=\"" << stem << ".png\">PNG</a>, <a href=\"" << stem << ".gp\">gnuplot script</a>)</figcaption>\n"
      << "</figure>\n";
  }
  if (!page.not_drawn.empty()) {
    h << "<p>Not drawn:</p>\n<ul>\n";
    for (const std::string& n : page.not_drawn) h << "<li>" << io::xml_escaped(n) << "</li>\n";
    h << "</ul>\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace triax::report
