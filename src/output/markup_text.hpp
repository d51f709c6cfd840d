#pragma once
// Text inside HTML and XML (rotviz test's index.html and junit.xml, the gallery's index.html,
// SVG figures): valid whatever the input.
#include <string>

namespace rotviz {

/// `text` with & < > " ' as entities; bytes that are not UTF-8, and Unicode's non-characters
/// (U+FFFE, U+FFFF and the other 64, which XML 1.0 forbids or discourages), as U+FFFD; the
/// control characters (below U+0020 but tab, newline and carriage return, which XML 1.0 forbids;
/// DEL and U+0080..009F, which it discourages) dropped. Every character of the result is one
/// XML 1.0 allows (its Char production).
std::string markup_escape(const std::string& text);

}  // namespace rotviz
