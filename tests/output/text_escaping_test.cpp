// The escaping functions of issue 31, items 8-10: terminal text (scene::printable_text), XML
// (markup_escape) and LaTeX (latex_text, latex_math), each against every character class it
// must handle.
#include "output/latex_overlay.hpp"
#include "output/markup_text.hpp"
#include "scene/user_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rotviz {
namespace {

// Every code point of [lo, hi] as UTF-8 (no surrogates).
std::string utf8(unsigned cp) {
  std::string s;
  if (cp < 0x80) {
    s += static_cast<char>(cp);
  } else if (cp < 0x800) {
    s += static_cast<char>(0xC0 | (cp >> 6));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    s += static_cast<char>(0xE0 | (cp >> 12));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    s += static_cast<char>(0xF0 | (cp >> 18));
    s += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  }
  return s;
}

TEST(PrintableText, EscapesC0C1DelAndBidiControls) {
  EXPECT_EQ(scene::printable_text("a\x1b]0;t\x07"
                                  "b"),
            "a\\x1b]0;t\\x07b");
  EXPECT_EQ(scene::printable_text("\x7f\r\n"), "\\x7f\\x0d\\x0a");
  for (unsigned cp = 0x80; cp <= 0x9F; ++cp) {
    char want[8];
    std::snprintf(want, sizeof want, "\\u%04x", cp);
    EXPECT_EQ(scene::printable_text(utf8(cp)), want) << cp;
  }
  for (unsigned cp : {0x2028u, 0x2029u, 0x202Au, 0x202Eu, 0x2066u, 0x2069u}) {
    EXPECT_EQ(scene::printable_text(utf8(cp)).substr(0, 2), "\\u") << cp;
  }
  // Kept: printable text beyond ASCII; and the result is idempotent.
  EXPECT_EQ(scene::printable_text("θ = 90° é \u00a0"), "θ = 90° é \u00a0");
  const std::string once = scene::printable_text("x\xc2\x9b\x1b[2K\xff");
  EXPECT_EQ(scene::printable_text(once), once);
}

// XML 1.0's Char production: #x9 | #xA | #xD | [#x20-#xD7FF] | [#xE000-#xFFFD] |
// [#x10000-#x10FFFF]; and rotviz drops the discouraged controls and non-characters too.
TEST(MarkupEscape, EmitsOnlyWhatXmlAllows) {
  EXPECT_EQ(markup_escape("a\xef\xbf\xbe"
                          "b\xef\xbf\xbf"
                          "c"),
            "a\xef\xbf\xbd"
            "b\xef\xbf\xbd"
            "c");
  EXPECT_EQ(markup_escape(utf8(0xFDD0) + utf8(0x1FFFE) + utf8(0x10FFFF)),
            "\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd");
  EXPECT_EQ(markup_escape("x\x7f\x01" + utf8(0x85) + utf8(0x9F) + "y"), "xy");
  EXPECT_EQ(markup_escape("<&>\"'\t\n"), "&lt;&amp;&gt;&quot;&#39;\t\n");
  for (unsigned cp = 0; cp < 0x30000; ++cp) {
    if (cp >= 0xD800 && cp < 0xE000) continue;
    const std::string out = markup_escape(utf8(cp));
    for (std::size_t i = 0; i < out.size();) {
      const std::size_t n = scene::utf8_char_length(out, i);
      ASSERT_GT(n, 0u);
      const unsigned c = scene::utf8_code_point(out, i, n);
      const bool allowed = c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) ||
                           (c >= 0xE000 && c <= 0xFFFD) || c >= 0x10000;
      EXPECT_TRUE(allowed) << "U+" << std::hex << cp << " gave U+" << c;
      i += n;
    }
  }
}

// Every character becomes printable ASCII that is no line break, or a command: no control,
// no raw byte beyond ASCII, no blank line (issue 31, item 10; the CLI test compiles them).
TEST(LatexOverlay, EveryCharacterIsMappedToPrintableAscii) {
  for (unsigned cp = 0; cp < 0x800; ++cp) {
    for (const std::string& out : {latex_text(utf8(cp)), latex_math(utf8(cp))}) {
      for (char c : out) {
        EXPECT_TRUE(c >= 0x20 && c < 0x7F) << "U+" << std::hex << cp << ": " << out;
      }
    }
  }
  EXPECT_EQ(latex_text("a\n\nb"), "a  b");
  EXPECT_EQ(latex_text("x\x7f\x01y"), "xy");
  EXPECT_EQ(latex_math("\\^"), "$\\mbox{\\textasciicircum}$");  // not \^, which math refuses
  EXPECT_EQ(latex_math("a\n\nb"), "$a\\ \\ b$");
  EXPECT_EQ(latex_text("~<"), "\\~{}\\ensuremath{<}");
}

}  // namespace
}  // namespace rotviz
