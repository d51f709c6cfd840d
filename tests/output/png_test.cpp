// PNG files: exact round trips, straight alpha, text and pHYs chunks, every colour type read as
// RGBA8, and hostile or broken files refused with the path in the message.
#include "output/png.hpp"
#include "output/output_error.hpp"
#include "output/temp_dir.hpp"

#include <gtest/gtest.h>
#include <png.h>
#include <sys/resource.h>

#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace rotviz {
namespace {

using testing::read_bytes;
using testing::TempDir;
using testing::write_bytes;

std::uint32_t be32(const std::string& b, std::size_t at) {
  return (std::uint32_t(std::uint8_t(b[at])) << 24) |
         (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint32_t(std::uint8_t(b[at + 3]));
}
void put_be32(std::string& b, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) b.push_back(static_cast<char>((v >> shift) & 0xff));
}

// CRC-32 of PNG (ISO 3309, polynomial 0xEDB88320, reflected), bit by bit.
std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (char ch : bytes) {
    c ^= std::uint8_t(ch);
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xffffffffu;
}

// The chunks of a PNG file: type and data, in order.
std::vector<std::pair<std::string, std::string>> chunks(const std::string& png) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::uint32_t length = be32(png, at);
    out.emplace_back(png.substr(at + 4, 4), png.substr(at + 8, length));
    at += 12 + length;
  }
  return out;
}

const char kSignature[] = "\x89PNG\r\n\x1a\n";

std::string chunk(const std::string& type, const std::string& data) {
  std::string out;
  put_be32(out, static_cast<std::uint32_t>(data.size()));
  out += type + data;
  put_be32(out, crc32(type + data));
  return out;
}

// A signature and a valid IHDR (RGBA8) claiming `width` × `height`, nothing else.
std::string header_only(std::uint32_t width, std::uint32_t height) {
  std::string ihdr;
  put_be32(ihdr, width);
  put_be32(ihdr, height);
  ihdr +=
      std::string("\x08\x06\x00\x00\x00", 5);  // depth 8, RGBA, deflate, no filter, no interlace
  return std::string(kSignature, 8) + chunk("IHDR", ihdr);
}

Image random_image(int w, int h, unsigned seed) {
  Image img(w, h);
  std::mt19937 rng(seed);
  for (auto& b : img.rgba) b = static_cast<std::uint8_t>(rng());
  return img;
}

template <typename F>
std::string output_error(F&& f) {
  try {
    f();
  } catch (const OutputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no OutputError thrown";
  return "";
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

TEST(Png, RoundTripIsExact) {
  TempDir dir;
  for (auto [w, h] : {std::pair{1, 1}, std::pair{37, 23}, std::pair{256, 3}}) {
    const Image img = random_image(w, h, static_cast<unsigned>(w * 1000 + h));
    const std::string path = dir / "round.png";
    save_png(path, img);
    const PngFile back = load_png(path);
    EXPECT_EQ(back.image.width, w);
    EXPECT_EQ(back.image.height, h);
    EXPECT_EQ(back.image.rgba, img.rgba);
  }
}

TEST(Png, HeaderIsRgba8OfTheImageSize) {
  TempDir dir;
  save_png(dir / "h.png", Image(300, 7));
  const std::string bytes = read_bytes(dir / "h.png");
  ASSERT_EQ(bytes.compare(0, 8, std::string(kSignature, 8)), 0);
  const auto c = chunks(bytes);
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c.front().first, "IHDR");
  EXPECT_EQ(be32(c.front().second, 0), 300u);
  EXPECT_EQ(be32(c.front().second, 4), 7u);
  EXPECT_EQ(c.front().second[8], 8);  // bit depth
  EXPECT_EQ(c.front().second[9], 6);  // colour type RGBA
  EXPECT_EQ(c.back().first, "IEND");
}

// An image whose every alpha is 255 (a figure on white) is written as RGB8 and reads back as the
// same RGBA: every channel value, rows repeating the row above (the UP filter), odd widths.
TEST(Png, OpaqueImageIsRgb8AndRoundTripsExactly) {
  TempDir dir;
  for (auto [w, h] : {std::pair{1, 1}, std::pair{37, 23}, std::pair{256, 5}}) {
    Image img = random_image(w, h, static_cast<unsigned>(w * 7 + h));
    for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    if (h > 2) std::copy_n(img.pixel(0, 1), w * 4, img.pixel(0, 2));  // row 2 repeats row 1
    const std::string path = dir / "opaque.png";
    save_png(path, img);
    const auto c = chunks(read_bytes(path));
    ASSERT_FALSE(c.empty());
    EXPECT_EQ(c.front().second[9], 2);  // colour type RGB
    const PngFile back = load_png(path);
    EXPECT_EQ(back.image.rgba, img.rgba);
    img.rgba[img.rgba.size() - 1] = 254;  // one alpha below 255: RGBA again
    save_png(path, img);
    EXPECT_EQ(chunks(read_bytes(path)).front().second[9], 6);
    EXPECT_EQ(load_png(path).image.rgba, img.rgba);
  }
}

TEST(Png, TransparentPixelsKeepTheirColour) {
  // Straight alpha: a premultiplying or alpha-dropping writer would lose these colours.
  TempDir dir;
  Image img(4, 1);
  const std::uint8_t px[4][4] = {
      {200, 100, 50, 0}, {10, 20, 30, 1}, {255, 255, 255, 128}, {0, 0, 0, 255}};
  for (int x = 0; x < 4; ++x) std::copy(px[x], px[x] + 4, img.pixel(x, 0));
  save_png(dir / "alpha.png", img);
  const PngFile back = load_png(dir / "alpha.png");
  EXPECT_EQ(back.image.rgba, img.rgba);
}

TEST(Png, TextChunksReadBack) {
  TempDir dir;
  PngWriteOptions options;
  options.text = {{"Software", "rotviz"}, {"Title", "Rotation about u at ω, 30°"}, {"Empty", ""}};
  save_png(dir / "t.png", Image(2, 2), options);
  const PngFile back = load_png(dir / "t.png");
  EXPECT_EQ(back.text, options.text);
  // Without text options there are no text chunks.
  save_png(dir / "n.png", Image(2, 2));
  EXPECT_TRUE(load_png(dir / "n.png").text.empty());
}

TEST(Png, PhysChunkForDpi) {
  TempDir dir;
  PngWriteOptions options;
  options.dpi = 300;
  save_png(dir / "dpi.png", Image(2, 2), options);
  bool found = false;
  for (const auto& [type, data] : chunks(read_bytes(dir / "dpi.png"))) {
    if (type != "pHYs") continue;
    found = true;
    ASSERT_EQ(data.size(), 9u);
    EXPECT_EQ(be32(data, 0), 11811u);  // 300 / 0.0254 m = 11811.02 pixels per metre
    EXPECT_EQ(be32(data, 4), 11811u);
    EXPECT_EQ(data[8], 1);  // the unit is the metre
  }
  EXPECT_TRUE(found);
  save_png(dir / "nodpi.png", Image(2, 2));
  for (const auto& c : chunks(read_bytes(dir / "nodpi.png"))) EXPECT_NE(c.first, "pHYs");
}

TEST(Png, WritesToAnOpenFile) {
  TempDir dir;
  const Image img = random_image(5, 4, 7);
  std::FILE* f = std::fopen((dir / "f.png").c_str(), "wb");
  ASSERT_NE(f, nullptr);
  write_png(f, img);
  std::fclose(f);
  EXPECT_EQ(load_png(dir / "f.png").image.rgba, img.rgba);
}

// Writes a PNG of any colour type with libpng directly (the decoder must read them all).
bool write_raw(std::FILE* f, int w, int h, int depth, int color, int interlace,
               const std::vector<png_bytep>& rows, const png_color* palette, int palette_size,
               const png_byte* trns, int trns_count) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, w, h, depth, color, interlace, PNG_COMPRESSION_TYPE_BASE,
               PNG_FILTER_TYPE_BASE);
  if (palette) png_set_PLTE(png, info, palette, palette_size);
  if (trns) png_set_tRNS(png, info, trns, trns_count, nullptr);
  png_write_info(png, info);
  png_write_image(png, const_cast<png_bytepp>(rows.data()));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

// One row of `bytes` per image row, all rows equal.
PngFile load_raw(const std::string& path, int w, int h, int depth, int color,
                 std::vector<png_byte> row, const png_color* palette = nullptr,
                 int palette_size = 0, const png_byte* trns = nullptr, int trns_count = 0,
                 int interlace = PNG_INTERLACE_NONE) {
  std::vector<std::vector<png_byte>> data(h, row);
  std::vector<png_bytep> rows;
  for (auto& r : data) rows.push_back(r.data());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  EXPECT_NE(f, nullptr);
  EXPECT_TRUE(
      write_raw(f, w, h, depth, color, interlace, rows, palette, palette_size, trns, trns_count));
  std::fclose(f);
  return load_png(path);
}

std::vector<std::uint8_t> first_pixel(const PngFile& p) {
  return {p.image.rgba.begin(), p.image.rgba.begin() + 4};
}
using Px = std::vector<std::uint8_t>;

TEST(Png, EveryColourTypeIsReadAsRgba8) {
  TempDir dir;
  const std::string path = dir / "c.png";
  EXPECT_EQ(first_pixel(load_raw(path, 1, 1, 8, PNG_COLOR_TYPE_GRAY, {77})), (Px{77, 77, 77, 255}));
  EXPECT_EQ(first_pixel(load_raw(path, 1, 1, 8, PNG_COLOR_TYPE_GRAY_ALPHA, {77, 10})),
            (Px{77, 77, 77, 10}));
  EXPECT_EQ(first_pixel(load_raw(path, 1, 1, 8, PNG_COLOR_TYPE_RGB, {1, 2, 3})),
            (Px{1, 2, 3, 255}));
  EXPECT_EQ(first_pixel(load_raw(path, 1, 1, 16, PNG_COLOR_TYPE_RGB_ALPHA,
                                 {0xab, 0xab, 0x12, 0x12, 0xff, 0xff, 0x80, 0x80})),
            (Px{0xab, 0x12, 0xff, 0x80}));
  // 1-bit grey: 1 0 1 1 0 0 0 0 → white, black, white, white.
  const PngFile bits = load_raw(path, 4, 1, 1, PNG_COLOR_TYPE_GRAY, {0xb0});
  EXPECT_EQ(bits.image.rgba,
            (Px{255, 255, 255, 255, 0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255}));
  // Palette with transparency.
  const png_color palette[2] = {{10, 20, 30}, {40, 50, 60}};
  const png_byte trns[2] = {255, 7};
  const PngFile pal = load_raw(path, 2, 1, 8, PNG_COLOR_TYPE_PALETTE, {1, 0}, palette, 2, trns, 2);
  EXPECT_EQ(pal.image.rgba, (Px{40, 50, 60, 7, 10, 20, 30, 255}));
  // Adam7 interlacing.
  std::vector<png_byte> row;
  for (int x = 0; x < 9; ++x)
    row.insert(row.end(), {png_byte(x), png_byte(2 * x), png_byte(3 * x), png_byte(200 + x)});
  const PngFile inter = load_raw(path, 9, 9, 8, PNG_COLOR_TYPE_RGB_ALPHA, row, nullptr, 0, nullptr,
                                 0, PNG_INTERLACE_ADAM7);
  ASSERT_EQ(inter.image.width, 9);
  for (int y = 0; y < 9; ++y) {
    for (int x = 0; x < 9; ++x) {
      EXPECT_EQ(inter.image.pixel(x, y)[1], 2 * x);
      EXPECT_EQ(inter.image.pixel(x, y)[3], 200 + x);
    }
  }
}

TEST(Png, MissingFile) {
  TempDir dir;
  const std::string path = dir / "absent.png";
  const std::string m = output_error([&] { load_png(path); });
  EXPECT_TRUE(contains(m, path)) << m;
}

TEST(Png, NotAPng) {
  TempDir dir;
  for (const std::string& bytes :
       {std::string("hello, this is text\n"), std::string(), std::string("\x89PN", 4)}) {
    const std::string path = dir / "fake.png";
    write_bytes(path, bytes);
    const std::string m = output_error([&] { load_png(path); });
    EXPECT_TRUE(contains(m, path)) << m;
  }
  // A directory is not a PNG file either.
  const std::string m = output_error([&] { load_png(dir.path().string()); });
  EXPECT_TRUE(contains(m, dir.path().string())) << m;
}

TEST(Png, TruncatedAndCorruptFiles) {
  TempDir dir;
  save_png(dir / "good.png", random_image(64, 64, 3));  // random pixels: a long IDAT
  const std::string good = read_bytes(dir / "good.png");
  for (std::size_t keep :
       {std::size_t{8}, std::size_t{20}, std::size_t{40}, good.size() / 2, good.size() - 13}) {
    const std::string path = dir / "cut.png";
    write_bytes(path, good.substr(0, keep));
    const std::string m = output_error([&] { load_png(path); });
    EXPECT_TRUE(contains(m, path)) << keep << ": " << m;
  }
  // A flipped byte inside IDAT: the CRC or the inflate fails.
  std::string corrupt = good;
  corrupt[good.size() / 2] = static_cast<char>(corrupt[good.size() / 2] ^ 0x5a);
  write_bytes(dir / "bad.png", corrupt);
  const std::string m = output_error([&] { load_png(dir / "bad.png"); });
  EXPECT_TRUE(contains(m, dir / "bad.png")) << m;
}

TEST(Png, CraftedHeaderIsWellFormed) {
  // The crafted IHDR is valid, so refusing the huge one below is the size limit at work: the
  // same bytes for a 2×2 image get past the header (and fail later, on the missing data).
  const std::string small = header_only(2, 2);
  const auto c = chunks(small);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].first, "IHDR");
  EXPECT_EQ(be32(small, 8 + 8 + 13), crc32("IHDR" + c[0].second));
  EXPECT_EQ(crc32("IEND"), 0xae426082u);  // the well-known CRC of an empty IEND chunk
  TempDir dir;
  write_bytes(dir / "small.png", small);
  const std::string m = output_error([&] { load_png(dir / "small.png"); });
  EXPECT_FALSE(contains(m, "limit")) << m;
}

#ifndef __SANITIZE_ADDRESS__  // used only where the address space can be limited (below)
// Exits 0 for an OutputError, 1 for any other exception (bad_alloc), 2 for success.
[[noreturn]] void load_with_little_memory(const std::string& path) {
  const rlim_t bytes = rlim_t{256} << 20;
  const rlimit limit{bytes, bytes};
  setrlimit(RLIMIT_AS, &limit);
  try {
    load_png(path);
  } catch (const OutputError&) {
    std::exit(0);
  } catch (...) {
    std::exit(1);
  }
  std::exit(2);
}
#endif

TEST(Png, HugeHeaderIsRefusedBeforeAllocating) {
  TempDir dir;
  const std::string path = dir / "huge.png";
  write_bytes(path, header_only(20000, 20000));  // 1.6 GB of RGBA if believed
  const std::string m = output_error([&] { load_png(path); });
  EXPECT_TRUE(contains(m, path)) << m;
  // In a child limited to 256 MB of address space an attempted allocation would throw
  // bad_alloc; refusing from the header alone is an OutputError.
#ifndef __SANITIZE_ADDRESS__  // ASan's shadow memory cannot live within a 256 MB address space
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(load_with_little_memory(path), ::testing::ExitedWithCode(0), "");
#endif
  // One side beyond the limit is refused too, even when the area is small.
  write_bytes(path, header_only(kMaxPngSide + 1, 1));
  EXPECT_TRUE(contains(output_error([&] { load_png(path); }), path));
}

TEST(Png, SideLimitIsExact) {
  TempDir dir;
  save_png(dir / "edge.png", Image(kMaxPngSide, 1));
  EXPECT_EQ(load_png(dir / "edge.png").image.width, kMaxPngSide);
  save_png(dir / "over.png", Image(1, kMaxPngSide + 1));
  EXPECT_THROW(load_png(dir / "over.png"), OutputError);
}

// Disabled: a known bug, reported to the lead. png_set_chunk_malloc_max() only raises a
// *benign* error ("chunk data is too large"), which libpng's reader treats as a warning by
// default, so a text chunk beyond kMaxPngTextBytes is still read whole. Enable once fixed.
TEST(Png, AreaLimitIsCheckedFromTheHeader) {
  TempDir dir;
  const std::string path = dir / "area.png";
  // The header and the start of an image data chunk: all that is read before the check.
  const std::string data = chunk("IDAT", std::string(16, '\0'));
  write_bytes(path, header_only(9000, 9000) + data);  // each side allowed, 81 M pixels are not
  std::string m = output_error([&] { load_png(path); });
  EXPECT_TRUE(contains(m, "9000x9000 pixels is beyond the limit of 67108864 pixels")) << m;
  // At the limit the header is accepted (and decoding then fails on the bad data).
  write_bytes(path, header_only(8192, 8192) + data);
  m = output_error([&] { load_png(path); });
  EXPECT_FALSE(contains(m, "limit")) << m;
}

TEST(Png, TextChunkCountIsBounded) {
  TempDir dir;
  PngWriteOptions options;
  for (int i = 0; i < kMaxPngTextChunks; ++i)
    options.text.push_back({"Comment", std::to_string(i)});
  save_png(dir / "many.png", Image(1, 1), options);
  EXPECT_EQ(load_png(dir / "many.png").text.size(), static_cast<std::size_t>(kMaxPngTextChunks));
  options.text.push_back({"Comment", "one too many"});
  save_png(dir / "many.png", Image(1, 1), options);
  const std::string m = output_error([&] { load_png(dir / "many.png"); });
  EXPECT_TRUE(contains(m, "chunk cache")) << m;
}

TEST(Png, ReadsFromAStream) {
  TempDir dir;
  Image image(3, 2);
  image.rgba[5] = 200;
  save_png(dir / "s.png", image);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen((dir / "s.png").c_str(), "rb"),
                                                     &std::fclose);
  ASSERT_TRUE(in);
  EXPECT_EQ(read_png(in.get(), "stream").image.rgba, image.rgba);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> empty(std::tmpfile(), &std::fclose);
  EXPECT_TRUE(contains(output_error([&] { read_png(empty.get(), "stream"); }),
                       "'stream' is not a PNG file"));
}

TEST(Png, OversizedTextChunkIsRefused) {
  TempDir dir;
  PngWriteOptions options;
  options.text = {{"Comment", std::string(kMaxPngTextBytes + 1000, 'a')}};
  options.compression = 9;
  save_png(dir / "text.png", Image(1, 1), options);
  // Refused outright or the chunk skipped: either way no text beyond the limit is read.
  try {
    const PngFile back = load_png(dir / "text.png");
    for (const auto& [key, value] : back.text) EXPECT_LE(value.size(), kMaxPngTextBytes) << key;
  } catch (const OutputError& e) {
    EXPECT_TRUE(contains(e.what(), dir / "text.png")) << e.what();
  }
}

TEST(Png, EncodingAnEmptyImageFails) {
  TempDir dir;
  EXPECT_THROW(save_png(dir / "empty.png", Image()), OutputError);
  EXPECT_TRUE(dir.entries().empty());  // nothing left behind
}

}  // namespace
}  // namespace rotviz
