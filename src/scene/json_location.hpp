#pragma once
// Where in a scene file an error is: a scene error names its place as a JSON path
// ("FILE.elements[2].color: ..."); a reader with the file in an editor wants the line and column.
#include <cstddef>
#include <optional>
#include <string>

namespace rotviz::scene {

/// "line L, column C" (from 1) where the value at `path` begins in the JSON `text`; `path` is a
/// chain of ".key" and "[index]" steps (".elements[2].color"). Empty when the text holds no
/// such value. Precondition: `text` parsed as JSON (a scan of the text, not a parser).
std::string json_location(const std::string& text, const std::string& path);

/// Where a scene error's message points in its file's `text`: the JSON path (".elements[2].color";
/// for an unknown key, the key's value), the line and column (from 1, in bytes) of the value or of
/// the token at fault inside an expression, and where the path ends in `message`.
struct JsonPlace {
  std::string path;
  int line = 0, column = 0;
  std::size_t path_end = 0;
};
/// The place of `message` (beginning with `origin` and a path) in `text`; nullopt when it names
/// none that the text holds.
std::optional<JsonPlace> place_of(const std::string& message, const std::string& origin,
                                  const std::string& text);

/// `message` with the line and column of its place added after the path, when it begins with
/// `origin` and a path into `text` ("a.json.elements[0].style (line 14, column 16): ..."), or
/// names an unknown key ("a.json (line 1, column 23): unknown key 'nmae' ..."); otherwise
/// `message` unchanged. A message about an expression ("expression 'E', column C: …") points at
/// that column of E where the file wrote it: the name or token at fault, not the value's start.
std::string with_location(const std::string& message, const std::string& origin,
                          const std::string& text);

}  // namespace rotviz::scene
