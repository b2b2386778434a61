#pragma once
/// DIR/index.html of `slender mission --out DIR` (docs/viewer.md): one self-contained page that
/// opens from disk without a server — the mission's summary table, its SVG plots inline, and the
/// 3D viewer with the plan embedded, or a note that this build has none.
#include <string>
#include <utility>
#include <vector>

namespace slender::io {

/// `summary_text`: the mission's human summary (mission_text). `files`: the mission's other files
/// (name → contents); each .svg among them is drawn inline, the rest are listed as links.
/// `viewer_page`: the viewer's page with the plan embedded (a whole HTML document, shown in an
/// iframe), or empty for a build without the viewer, which the report then says.
std::string mission_report_html(const std::string& title, bool complete, const std::string& summary_text,
                                const std::vector<std::pair<std::string, std::string>>& files,
                                const std::string& viewer_page);

/// Text with &, <, > and " escaped for HTML.
std::string html_escape(const std::string& text);

}  // namespace slender::io
