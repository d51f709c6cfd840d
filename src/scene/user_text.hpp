#pragma once
// User text quoted in a message (issue 18). Every message rotviz prints or writes that quotes what
// a user typed or a file held (scene JSON, --set values, text templates, view scripts, manifests,
// convert's JSON Lines) must itself be valid UTF-8 on one line, whatever the input bytes. Quote
// user text through printable_text(); a message assembled elsewhere can be passed through it as
// a whole (it is idempotent on its own output). SceneError does so in its constructor.
#include <cstddef>
#include <string>
#include <string_view>

namespace rotviz::scene {

/// Whether `text` is valid UTF-8 (RFC 3629): no overlong forms, no surrogates (U+D800..DFFF),
/// nothing beyond U+10FFFF, no truncated sequence.
bool valid_utf8(std::string_view text);

/// The index of the first byte of `text` that starts no valid UTF-8 character, or npos.
std::size_t first_invalid_utf8(std::string_view text);

/// The length (1 to 4) of the valid UTF-8 character that starts at text[pos], or 0 when the bytes
/// there are not one (a stray continuation byte, an overlong form, a surrogate, a truncated
/// sequence). Precondition: pos < text.size().
std::size_t utf8_char_length(std::string_view text, std::size_t pos);

/// The code point of the valid UTF-8 character of `len` bytes (utf8_char_length) at text[pos].
unsigned utf8_code_point(std::string_view text, std::size_t pos, std::size_t len);

/// How many characters of a user's key, name or value a message quotes (then "…").
constexpr std::size_t kQuotedChars = 64;

/// No limit on the characters printable_text keeps.
constexpr std::size_t kWholeText = static_cast<std::size_t>(-1);

/// `text` made safe to quote and to print on a terminal: every valid UTF-8 character kept whole;
/// every byte that does not start one, and every C0 control character and DEL (U+0000..001F,
/// U+007F: ESC among them, so no escape sequence survives), written as the four ASCII characters
/// \xNN; the C1 controls U+0080..009F, the separators U+2028/2029 and the bidirectional controls
/// U+202A..202E, U+2066..2069 written as the six ASCII characters \uNNNN (so the result is
/// valid UTF-8 on one line, and a terminal shows it rather than acting on it). When the text has
/// more than `max_chars` characters, the first `max_chars` are kept and "…" is appended: a
/// character is never cut. A backslash typed by the user stays a backslash.
std::string printable_text(std::string_view text, std::size_t max_chars = kWholeText);

/// The one character at text[pos] for "unexpected character 'X'": printable_text of the whole
/// UTF-8 character there (or of the lone byte when none starts there). Precondition:
/// pos < text.size().
std::string printable_char_at(std::string_view text, std::size_t pos);

}  // namespace rotviz::scene
