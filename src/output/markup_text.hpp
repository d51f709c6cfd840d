#pragma once
// Text inside HTML and XML (rotviz test's index.html and junit.xml, the gallery's index.html,
// SVG figures): valid whatever the input.
#include <string>

namespace rotviz {

/// `text` with & < > " ' as entities, bytes that are not UTF-8 as U+FFFD, and the control
/// characters XML 1.0 forbids (all below U+0020 but tab, newline and carriage return) dropped.
std::string markup_escape(const std::string& text);

}  // namespace rotviz
