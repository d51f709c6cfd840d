// Fuzz target: the figure record of `rotviz render --from-png FIG.png`, inside a valid PNG. The
// first byte chooses the text chunk (even: tEXt, odd: uncompressed iTXt), the rest is the
// record's text: the target wraps it in a well-formed 1×1 PNG (signature, IHDR, the text chunk
// with its CRC, IDAT, IEND), so every input gets past libpng and reaches the record's JSON
// parser, then parses the recorded scene as --from-png does. An OutputError or SceneError with a
// printable one-line message is the expected answer to a hostile record; anything else
// escaping, a crash (a record nested 100000 deep used to overflow the stack), a hang or a
// sanitizer finding is a bug.
#include "figure/figure_record.hpp"
#include "output/output_error.hpp"
#include "output/png.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_error.hpp"
#include "strict_json.hpp"

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace {

// CRC-32 of PNG chunks (ISO 3309 polynomial 0xEDB88320, reflected; PNG spec, annex D).
std::uint32_t crc32(const std::string& bytes) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (const char b : bytes) c = table[(c ^ static_cast<unsigned char>(b)) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::string big_endian(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

std::string chunk(const std::string& type, const std::string& data) {
  const std::string body = type + data;
  return big_endian(static_cast<std::uint32_t>(data.size())) + body + big_endian(crc32(body));
}

std::string png_with_text(bool international, const std::string& text) {
  using namespace std::string_literals;
  const std::string header = "\x89PNG\r\n\x1a\n"s;
  // 1×1, 8 bits, RGBA, deflate, adaptive filters, not interlaced.
  const std::string ihdr = chunk("IHDR", "\0\0\0\1\0\0\0\1\x08\x06\0\0\0"s);
  const std::string keyword = rotviz::kFigureRecordKeyword;
  // iTXt: keyword, 0, compression flag 0, method 0, empty language and translated keyword.
  const std::string record = international ? chunk("iTXt", keyword + "\0\0\0\0\0"s + text)
                                           : chunk("tEXt", keyword + "\0"s + text);
  // The one row (filter 0, four zero bytes) as a zlib stream of one stored block.
  const std::string idat = chunk("IDAT", "\x78\x01\x01\x05\x00\xfa\xff\0\0\0\0\0\x00\x05\x00\x01"s);
  return header + ihdr + record + idat + chunk("IEND", "");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string png = png_with_text((data[0] & 1) != 0,
                                  std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(fmemopen(png.data(), png.size(), "rb"),
                                                     &std::fclose);
  if (!in) return 0;
  try {
    const rotviz::PngFile file = rotviz::read_png(in.get(), "fuzz.png");
    const rotviz::FigureRecord r = rotviz::figure_record_of(file.text, "fuzz.png");
    rotviz::scene::parse_scene(r.scene, r.origin);
  } catch (const rotviz::OutputError& e) {
    if (!rotviz::fuzz::printable_message(e.what())) std::abort();
  } catch (const rotviz::scene::SceneError& e) {
    if (!rotviz::fuzz::printable_message(e.what())) std::abort();
  }
  return 0;
}
