#pragma once
// The lines of a run of figure text. The PNG's text (Dear ImGui) breaks a line at every "\n",
// the next line one font size lower at the same left edge; SVG's <text>, cairo's show_text and
// TeX would run the lines together (or, for TeX, end the paragraph at a blank line), so every
// vector writer sets a run line by line with these.
#include <string>
#include <vector>

namespace rotviz {

/// `text` split at "\n", "\r\n" and "\r"; at least one line (empty lines kept, in place).
std::vector<std::string> text_lines(const std::string& text);

}  // namespace rotviz
