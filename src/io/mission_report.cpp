#include "slender/io/mission_report.hpp"

#include <fmt/format.h>

namespace slender::io {

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string mission_report_html(const std::string& title, bool complete, const std::string& summary_text,
                                const std::vector<std::pair<std::string, std::string>>& files,
                                const std::string& viewer_page) {
  std::string html = fmt::format(
      "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{0}</title>\n<style>\n"
      "body {{ font: 14px/1.4 system-ui, sans-serif; margin: 1em 2em; color: #222; }}\n"
      "pre {{ background: #f5f5f5; padding: .6em; overflow-x: auto; }}\n"
      ".status {{ padding: .3em .6em; display: inline-block; border-radius: 3px; }}\n"
      ".done {{ background: #e6f4e6; }} .partial {{ background: #c62828; color: #fff; }}\n"
      "iframe {{ width: 100%; height: 720px; border: 1px solid #ccc; }}\n"
      ".plot svg {{ max-width: 100%; height: auto; }}\n"
      "#no-viewer {{ background: #fff3cd; padding: .6em; }}\n"
      "</style>\n</head>\n<body>\n<h1>{0}</h1>\n<p class=\"status {1}\">{2}</p>\n",
      html_escape(title), complete ? "done" : "partial",
      complete ? "The mission is done." : "The mission is NOT done: see the summary.");
  html += "<h2>3D view</h2>\n";
  if (viewer_page.empty())
    html += "<p id=\"no-viewer\">No 3D view: this slender was built without the viewer's page "
            "(-DSLENDER_VIEWER=OFF, or without apps/viewer/node_modules at build time). The tables and plots "
            "below are the whole report.</p>\n";
  else
    html += "<p>The planned insertion, played from the data embedded in this file (no server): the arm coloured "
            "by its clearance, the loaded arm (orange) beside the even split, the tool's path dashed.</p>\n"
            "<iframe id=\"viewer\" title=\"3D view\" srcdoc=\"" +
            html_escape(viewer_page) + "\"></iframe>\n";
  html += "<h2>Summary</h2>\n<pre>" + html_escape(summary_text) + "</pre>\n";
  for (const auto& [name, content] : files) {
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".svg") == 0) {
      const auto start = content.find("<svg");
      html += fmt::format("<h2>{}</h2>\n<div class=\"plot\">{}</div>\n", html_escape(name),
                          start == std::string::npos ? std::string() : content.substr(start));
    }
  }
  html += "<h2>Files</h2>\n<ul>\n";
  for (const auto& [name, content] : files)
    html += fmt::format("<li><a href=\"{0}\">{0}</a></li>\n", html_escape(name));
  html += "</ul>\n</body>\n</html>\n";
  return html;
}

}  // namespace slender::io
