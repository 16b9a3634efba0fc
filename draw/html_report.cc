// The report page: inline SVG figures in a responsive grid, plain CSS.
#include "draw/html_report.h"

#include <fmt/format.h>

#include "draw/svg_canvas.h"

namespace pocsynth::draw {

std::string HtmlReport(const std::string& title, const std::string& query,
                       const std::vector<ReportRow>& rows) {
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>{0}</title>\n<style>\n"
      "body {{ font-family: 'DejaVu Sans', Arial, sans-serif; margin: 24px; color: #222; }}\n"
      "h1 {{ font-size: 22px; margin: 0 0 4px 0; }}\n"
      ".query {{ color: #555; margin-bottom: 18px; }}\n"
      ".grid {{ display: grid; grid-template-columns: repeat(auto-fill, minmax(420px, 1fr)); "
      "gap: 18px; }}\n"
      "figure {{ margin: 0; border: 1px solid #ccc; border-radius: 6px; padding: 10px; "
      "background: #fff; }}\n"
      "figure svg {{ width: 100%; height: auto; display: block; }}\n"
      "figcaption h2 {{ font-size: 15px; margin: 8px 0 4px 0; }}\n"
      "figcaption p {{ margin: 2px 0; font-size: 13px; }}\n"
      "code {{ display: block; background: #e8eef6; padding: 4px 6px; font-size: 12px; "
      "overflow-wrap: anywhere; }}\n"
      "</style>\n</head>\n<body>\n<h1>{0}</h1>\n<div class=\"query\">{1} &middot; {2} "
      "mechanisms</div>\n<div class=\"grid\">\n",
      XmlEscape(title), XmlEscape(query), rows.size());
  for (const ReportRow& row : rows) {
    // Inline SVG: the document without its XML declaration.
    std::string svg = row.svg;
    if (svg.rfind("<?xml", 0) == 0) svg.erase(0, svg.find("?>") + 2);
    html += fmt::format("<figure class=\"mechanism\">\n{}<figcaption><h2>{}</h2>\n", svg,
                        XmlEscape(row.heading));
    for (const std::string& line : row.results) {
      html += fmt::format("<p>{}</p>\n", XmlEscape(line));
    }
    html += fmt::format("<code>{}</code></figcaption>\n</figure>\n", XmlEscape(row.command));
  }
  html += "</div>\n</body>\n</html>\n";
  return html;
}

}  // namespace pocsynth::draw
