#include "output/png.hpp"

#include "output/atomic_file.hpp"
#include "output/output_error.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstring>
#include <memory>

namespace rotviz {
namespace {

// libpng reports errors by longjmp. Everything that owns memory lives outside the functions
// that call setjmp, so no destructor is skipped; the message is kept here for the exception.
struct ErrorSink {
  char message[256] = "";
};

void on_error(png_structp png, png_const_charp msg) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", msg);
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

// Returns false (with sink.message set) on a libpng error.
bool encode(std::FILE* out, const Image& image, const PngWriteOptions& options,
            const std::vector<png_text>& text, const std::vector<png_bytep>& rows,
            ErrorSink& sink) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, out);
  png_set_compression_level(png, options.compression);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  if (options.dpi > 0) {
    const auto ppm = static_cast<png_uint_32>(options.dpi / 0.0254 + 0.5);  // pixels per metre
    png_set_pHYs(png, info, ppm, ppm, PNG_RESOLUTION_METER);
  }
  if (!text.empty()) png_set_text(png, info, text.data(), static_cast<int>(text.size()));
  png_write_info(png, info);
  png_write_image(png, const_cast<png_bytepp>(rows.data()));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool decode(std::FILE* in, PngFile& result, std::vector<std::uint8_t>& pixels,
            std::vector<png_bytep>& rows, ErrorSink& sink) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, in);
  png_set_user_limits(png, kMaxPngSide, kMaxPngSide);  // refuse before allocating
  png_set_chunk_malloc_max(png, kMaxPngTextBytes);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  const int color = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (depth == 16) png_set_strip_16(png);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if (!(color & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS)) {
    png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != width * 4) {
    std::snprintf(sink.message, sizeof sink.message, "unsupported pixel layout");
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  pixels.assign(static_cast<std::size_t>(width) * height * 4, 0);
  rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = pixels.data() + static_cast<std::size_t>(y) * width * 4;
  png_read_image(png, rows.data());
  png_read_end(png, info);
  png_textp text = nullptr;
  const int count = png_get_text(png, info, &text, nullptr);
  for (int i = 0; i < count; ++i) {
    result.text.emplace_back(text[i].key, std::string(text[i].text, text[i].text_length ? text[i].text_length : text[i].itxt_length));
  }
  result.image.width = static_cast<int>(width);
  result.image.height = static_cast<int>(height);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

void write_png(std::FILE* out, const Image& image, const PngWriteOptions& options) {
  std::vector<png_text> text(options.text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    text[i] = {};
    text[i].compression = PNG_ITXT_COMPRESSION_NONE;  // UTF-8
    text[i].key = const_cast<char*>(options.text[i].first.c_str());
    text[i].text = const_cast<char*>(options.text[i].second.c_str());
    text[i].itxt_length = options.text[i].second.size();
  }
  std::vector<png_bytep> rows(image.height);
  for (int y = 0; y < image.height; ++y) rows[y] = const_cast<png_bytep>(image.pixel(0, y));
  ErrorSink sink;
  if (!encode(out, image, options, text, rows, sink)) {
    throw OutputError(std::string("PNG encoding failed: ") + sink.message);
  }
  if (std::ferror(out)) throw OutputError(std::string("PNG write failed: ") + std::strerror(errno));
}

void save_png(const std::string& path, const Image& image, const PngWriteOptions& options) {
  write_atomically(path, [&](std::FILE* f) { write_png(f, image, options); });
}

PngFile load_png(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!in) throw OutputError("cannot open '" + path + "': " + std::strerror(errno));
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, 8, in.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    throw OutputError("'" + path + "' is not a PNG file");
  }
  std::rewind(in.get());
  PngFile result;
  std::vector<png_bytep> rows;
  ErrorSink sink;
  if (!decode(in.get(), result, result.image.rgba, rows, sink)) {
    throw OutputError("cannot decode '" + path + "': " + sink.message);
  }
  return result;
}

}  // namespace rotviz
