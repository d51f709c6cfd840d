#include "output/png.hpp"

#include "output/atomic_file.hpp"
#include "output/output_error.hpp"

#include <libdeflate.h>
#include <png.h>

#include <algorithm>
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
  char warning[256] = "";  // the last warning: it often says why an error followed
};

void on_error(png_structp png, png_const_charp msg) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", msg);
  png_longjmp(png, 1);
}
void on_warning(png_structp png, png_const_charp msg) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->warning, sizeof sink->warning, "%s", msg);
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
  // libpng counts this down once a chunk and refuses the chunk that brings it to 1.
  png_set_chunk_cache_max(png, kMaxPngTextChunks + 2);
  png_set_benign_errors(png, 0);  // an oversized chunk is refused, not merely warned about
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  const int color = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (static_cast<long>(width) * static_cast<long>(height) > kMaxPngPixels) {
    std::snprintf(sink.message, sizeof sink.message,
                  "%ux%u pixels is beyond the limit of %ld pixels", width, height, kMaxPngPixels);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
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

// Whether every alpha byte is 255.
bool is_opaque(const Image& image) {
  // Eight bytes (two pixels) at a time: every alpha byte must be 0xff.
  const std::uint8_t* p = image.rgba.data();
  const std::size_t n = image.rgba.size();
  constexpr std::uint64_t kAlpha = 0xff000000ff000000ull;  // little-endian RGBA: bytes 3 and 7
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t v;
    std::memcpy(&v, p + i, 8);
    if ((v & kAlpha) != kAlpha) return false;
  }
  for (; i < n; i += 4) {
    if (p[i + 3] != 0xff) return false;
  }
  return true;
}

}  // namespace

void write_png(std::FILE* out, const Image& image, const PngWriteOptions& options) {
  // PNG (ISO/IEC 15948): signature, IHDR, pHYs, iTXt, one IDAT, IEND. An image whose every alpha
  // is 255 (a figure on white) is written as RGB, otherwise as RGBA: a quarter fewer bytes to
  // deflate, the same pixels when read back as RGBA. Each row is filtered with UP when it equals
  // the row above (the background rows of a figure: all zeros) and with SUB otherwise; the
  // filtered bytes are one zlib stream from libdeflate.
  if (image.width < 1 || image.height < 1 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw OutputError("PNG encoding failed: the image is empty or its size does not match (" +
                      std::to_string(image.width) + "x" + std::to_string(image.height) + ")");
  }
  const bool opaque = is_opaque(image);
  const std::size_t channels = opaque ? 3 : 4;
  const std::size_t rgba_stride = static_cast<std::size_t>(image.width) * 4;
  const std::size_t stride = static_cast<std::size_t>(image.width) * channels;
  const std::size_t filtered_size = (stride + 1) * image.height;
  // Not zero-initialized (3.7 MB a 1280x720 frame): every byte is written below. One spare byte
  // at the end takes the RGB loop's 4-byte store of the last pixel.
  const std::unique_ptr<std::uint8_t[]> filtered(new std::uint8_t[filtered_size + 1]);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* row = image.pixel(0, y);
    std::uint8_t* f = &filtered[(stride + 1) * y];
    if (y > 0 && std::memcmp(row, image.pixel(0, y - 1), rgba_stride) == 0) {
      f[0] = 2;  // UP: row − above = 0
      std::memset(f + 1, 0, stride);
      continue;
    }
    f[0] = 1;  // SUB: each byte minus the same channel of the pixel to its left
    std::uint8_t* d = f + 1;
    if (opaque) {
      // Four bytes at a time (SWAR): a − b in each byte without borrows between bytes,
      // ((a | H) − (b & ~H)) ^ ((a ^ ~b) & H) with H the bytes' high bits; the 4-byte store
      // writes the alpha difference one byte ahead, where the next pixel (or, at the row's end,
      // the next row's filter byte) is written after it.
      constexpr std::uint32_t H = 0x80808080u;
      std::uint32_t before = 0;
      for (int x = 0; x < image.width; ++x) {
        std::uint32_t here;
        std::memcpy(&here, row + 4 * x, 4);
        const std::uint32_t diff = ((here | H) - (before & ~H)) ^ ((here ^ ~before) & H);
        std::memcpy(d + 3 * x, &diff, 4);
        before = here;
      }
    } else {
      std::memcpy(d, row, 4);
      for (std::size_t i = 4; i < rgba_stride; ++i) {
        d[i] = static_cast<std::uint8_t>(row[i] - row[i - 4]);
      }
    }
  }
  std::unique_ptr<libdeflate_compressor, void (*)(libdeflate_compressor*)> compressor(
      libdeflate_alloc_compressor(std::clamp(options.compression, 1, 12)), libdeflate_free_compressor);
  if (!compressor) throw OutputError("PNG encoding failed: out of memory");
  const std::size_t bound = libdeflate_zlib_compress_bound(compressor.get(), filtered_size);
  const std::unique_ptr<std::uint8_t[]> idat(new std::uint8_t[bound]);  // not zero-initialized
  const std::size_t idat_size = libdeflate_zlib_compress(compressor.get(), filtered.get(),
                                                         filtered_size, idat.get(), bound);
  if (idat_size == 0) throw OutputError("PNG encoding failed: the compressor gave no output");

  std::vector<std::uint8_t> file = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  auto u32 = [](std::vector<std::uint8_t>& v, std::uint32_t x) {
    v.insert(v.end(), {static_cast<std::uint8_t>(x >> 24), static_cast<std::uint8_t>(x >> 16),
                       static_cast<std::uint8_t>(x >> 8), static_cast<std::uint8_t>(x)});
  };
  auto chunk = [&](const char* type, const std::uint8_t* data, std::size_t size) {
    u32(file, static_cast<std::uint32_t>(size));
    const std::size_t start = file.size();
    file.insert(file.end(), type, type + 4);
    file.insert(file.end(), data, data + size);
    u32(file, libdeflate_crc32(0, &file[start], size + 4));
  };
  std::vector<std::uint8_t> header;
  u32(header, static_cast<std::uint32_t>(image.width));
  u32(header, static_cast<std::uint32_t>(image.height));
  // 8-bit RGB (2) or RGBA (6), deflate, adaptive filters, no interlace.
  header.insert(header.end(), {8, static_cast<std::uint8_t>(opaque ? 2 : 6), 0, 0, 0});
  chunk("IHDR", header.data(), header.size());
  if (options.dpi > 0) {
    std::vector<std::uint8_t> phys;
    const auto ppm = static_cast<std::uint32_t>(options.dpi / 0.0254 + 0.5);  // pixels per metre
    u32(phys, ppm);
    u32(phys, ppm);
    phys.push_back(1);  // unit: metre
    chunk("pHYs", phys.data(), phys.size());
  }
  for (const auto& [key, value] : options.text) {
    // iTXt: keyword, NUL, uncompressed, method 0, empty language tag, empty translated keyword.
    std::vector<std::uint8_t> text(key.begin(), key.end());
    text.insert(text.end(), {0, 0, 0, 0, 0});
    text.insert(text.end(), value.begin(), value.end());
    chunk("iTXt", text.data(), text.size());
  }
  chunk("IDAT", idat.get(), idat_size);
  chunk("IEND", nullptr, 0);
  if (std::fwrite(file.data(), 1, file.size(), out) != file.size() || std::ferror(out)) {
    throw OutputError(std::string("PNG write failed: ") + std::strerror(errno));
  }
}

void save_png(const std::string& path, const Image& image, const PngWriteOptions& options) {
  write_atomically(path, [&](std::FILE* f) { write_png(f, image, options); });
}

void save_png(const Directory& dir, const std::string& name, const Image& image,
              const PngWriteOptions& options) {
  write_atomically(dir, name, [&](std::FILE* f) { write_png(f, image, options); });
}

PngFile load_png(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!in) throw OutputError("cannot open '" + path + "': " + std::strerror(errno));
  return read_png(in.get(), path);
}

PngFile read_png(std::FILE* in, const std::string& name) {
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, 8, in) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    throw OutputError("'" + name + "' is not a PNG file");
  }
  std::rewind(in);
  PngFile result;
  std::vector<png_bytep> rows;
  ErrorSink sink;
  if (!decode(in, result, result.image.rgba, rows, sink)) {
    const std::string why = sink.warning[0] != 0 ? std::string(" (") + sink.warning + ")" : "";
    throw OutputError("cannot decode '" + name + "': " + sink.message + why);
  }
  return result;
}

}  // namespace rotviz
