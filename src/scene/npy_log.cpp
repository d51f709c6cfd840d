// NumPy's .npy format, version 1.0 to 3.0: the magic "\x93NUMPY", a version, the header's length
// (2 bytes little-endian in 1.0, 4 in 2.0 and 3.0), a header that is a Python dict literal
// {'descr': '<f8', 'fortran_order': False, 'shape': (N, 4), } padded with spaces and '\n', then
// the array's bytes. Read here: little-endian float64 ('<f8') or float32 ('<f4'), C or Fortran
// order, shapes N x 3 x 3 (matrices), N x 3 (rotation vectors, radians) and N x k with the
// columns given by --columns as indices from 0 (required for N x 4, a quaternion's order never
// being guessed, and for a time column). The header is parsed strictly: exactly those three keys,
// at most kMaxNpyHeaderBytes. The data are read in chunks of rows (memory proportional to the
// samples kept); the file's size must be exactly the header's plus the array's.
// Source: https://numpy.org/doc/stable/reference/generated/numpy.lib.format.html
#include "scene/log_columns.hpp"
#include "scene/log_reader.hpp"
#include "scene/scene_error.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <memory>

namespace rotviz::scene::log {

namespace {

struct NpyHeader {
  std::string descr;
  bool fortran = false;
  std::vector<std::uint64_t> shape;
};

// A strict reader of the header's dict literal.
class HeaderParser {
 public:
  HeaderParser(std::string_view s, const std::string& path) : s_(s), path_(path) {}

  NpyHeader parse() {
    NpyHeader h;
    bool seen[3] = {false, false, false};
    ws();
    expect('{');
    for (;;) {
      ws();
      if (peek() == '}') break;
      const std::string key = string();
      ws();
      expect(':');
      ws();
      int which = -1;
      if (key == "descr") {
        which = 0;
        h.descr = string();
      } else if (key == "fortran_order") {
        which = 1;
        if (literal("True")) {
          h.fortran = true;
        } else if (!literal("False")) {
          bad("'fortran_order' must be True or False");
        }
      } else if (key == "shape") {
        which = 2;
        h.shape = tuple();
      } else {
        bad("unknown key '" + key + "' (expected 'descr', 'fortran_order', 'shape')");
      }
      if (seen[which]) bad("key '" + key + "' given twice");
      seen[which] = true;
      ws();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      ws();
      if (peek() != '}') bad("expected ',' or '}'");
    }
    ++pos_;
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\n')) ++pos_;
    if (pos_ != s_.size()) bad("text after the header's '}'");
    if (!seen[0] || !seen[1] || !seen[2])
      bad("the header needs 'descr', 'fortran_order' and 'shape'");
    return h;
  }

 private:
  [[noreturn]] void bad(const std::string& what) const {
    throw SceneError(path_ + ": not a valid .npy header (at byte " + std::to_string(pos_ + 1) +
                     " of the header): " + what);
  }
  char peek() const { return pos_ < s_.size() ? s_[pos_] : '\0'; }
  void ws() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\n')) ++pos_;
  }
  void expect(char c) {
    if (peek() != c) bad(std::string("expected '") + c + "'");
    ++pos_;
  }
  bool literal(std::string_view lit) {
    if (s_.substr(pos_, lit.size()) != lit) return false;
    pos_ += lit.size();
    return true;
  }
  std::string string() {
    const char q = peek();
    if (q != '\'' && q != '"') bad("expected a quoted string");
    const std::size_t end = s_.find(q, pos_ + 1);
    if (end == std::string_view::npos || end - pos_ > 64) bad("unterminated or overlong string");
    std::string out(s_.substr(pos_ + 1, end - pos_ - 1));
    pos_ = end + 1;
    return out;
  }
  std::vector<std::uint64_t> tuple() {
    expect('(');
    std::vector<std::uint64_t> out;
    for (;;) {
      ws();
      if (peek() == ')') break;
      std::uint64_t v = 0;
      const auto res = std::from_chars(s_.data() + pos_, s_.data() + s_.size(), v);
      if (res.ec != std::errc() || res.ptr == s_.data() + pos_) bad("a shape holds integers >= 0");
      pos_ = static_cast<std::size_t>(res.ptr - s_.data());
      if (out.size() == 3) bad("more than 3 dimensions");
      out.push_back(v);
      ws();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() != ')') bad("expected ',' or ')' in the shape");
    }
    ++pos_;
    return out;
  }

  std::string_view s_;
  const std::string& path_;
  std::size_t pos_ = 0;
};

std::string shape_text(const std::vector<std::uint64_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

}  // namespace

OrientationLog read_npy(const std::string& path, const LogOptions& opt) {
  File file(path, opt.open);
  char pre[12];
  const std::size_t got = file.read_at(pre, sizeof pre, 0);
  if (got < 10 || std::memcmp(pre, "\x93NUMPY", 6) != 0)
    throw SceneError(path + " is not a .npy file (no \\x93NUMPY magic at its start)");
  const int major = static_cast<unsigned char>(pre[6]);
  if (major < 1 || major > 3)
    throw SceneError(path + ": .npy version " + std::to_string(major) +
                     " is not supported (1 to 3)");
  std::uint64_t header_len = 0, header_at = 0;
  if (major == 1) {
    header_len = static_cast<unsigned char>(pre[8]) | (static_cast<unsigned char>(pre[9]) << 8);
    header_at = 10;
  } else {
    if (got < 12) throw SceneError(path + ": truncated .npy header");
    for (int k = 3; k >= 0; --k)
      header_len = header_len << 8 | static_cast<unsigned char>(pre[8 + k]);
    header_at = 12;
  }
  if (header_len > kMaxNpyHeaderBytes)
    throw SceneError(path + ": the .npy header is " + std::to_string(header_len) +
                     " bytes long; at most " + std::to_string(kMaxNpyHeaderBytes) + " are read");
  std::string text(header_len, '\0');
  if (file.read_at(text.data(), header_len, header_at) != header_len)
    throw SceneError(path + ": truncated .npy header");
  if (text.find('\0') != std::string::npos || first_invalid_utf8(text) != std::string::npos)
    throw SceneError(path + ": not a valid .npy header (binary bytes in it)");
  const NpyHeader h = HeaderParser(text, path).parse();

  std::size_t item = 0;
  if (h.descr == "<f8") {
    item = 8;
  } else if (h.descr == "<f4") {
    item = 4;
  } else {
    throw SceneError(path + ": dtype '" + h.descr +
                     "' is not read; a log array must be little-endian float64 ('<f8') or "
                     "float32 ('<f4')");
  }
  const bool matrices = h.shape.size() == 3;
  if (!(h.shape.size() == 2 || (matrices && h.shape[1] == 3 && h.shape[2] == 3)))
    throw SceneError(path + ": an array of shape " + shape_text(h.shape) +
                     " is no log; expected N x 3 x 3 (matrices), N x 3 (rotation vectors) or N x k "
                     "with --columns");
  const std::uint64_t rows = h.shape[0];
  const std::uint64_t k = matrices ? 9 : h.shape[1];
  if (rows == 0) throw SceneError(path + " holds no sample: the array has 0 rows");
  if (rows > opt.max_samples)
    throw SceneError(path + ": " + std::to_string(rows) + " rows, more than " +
                     std::to_string(opt.max_samples) + " samples (the limit of a log)");
  if (k == 0 || k > 1024)
    throw SceneError(path + ": an array of shape " + shape_text(h.shape) +
                     " is no log (1 to 1024 columns)");
  const std::uint64_t data_at = header_at + header_len;
  const std::uint64_t need = rows * k * item;  // <= 1e7 * 1024 * 8: no overflow
  const std::uint64_t size = file.size();
  if (size != data_at + need)
    throw SceneError(path + ": the header's shape " + shape_text(h.shape) + " needs " +
                     std::to_string(need) + " bytes of data, the file holds " +
                     std::to_string(size > data_at ? size - data_at : 0) +
                     (size < data_at + need ? " (truncated)" : ""));

  ColumnSpec spec;
  if (!opt.columns.empty()) {
    if (matrices)
      throw SceneError(path + ": --columns does not apply to an N x 3 x 3 array of matrices");
    spec = parse_column_spec(opt.columns, true);
    auto check = [&](const ColumnSpec::Column& c) {
      if (c.index >= k)
        throw SceneError(path + ": --columns names column " + std::to_string(c.index) +
                         ", but the array " + shape_text(h.shape) + " has columns 0 to " +
                         std::to_string(k - 1));
    };
    if (spec.has_time) check(spec.time);
    for (const auto& c : spec.rotation) check(c);
    for (const auto& c : spec.position) check(c);
  } else if (matrices) {
    spec.kind = ColumnSpec::Rotation::Matrix;
    for (std::size_t j = 0; j < 9; ++j) spec.rotation.push_back({std::to_string(j), j});
  } else if (k == 3) {
    spec.kind = ColumnSpec::Rotation::Rotvec;
    for (std::size_t j = 0; j < 3; ++j) spec.rotation.push_back({std::to_string(j), j});
  } else if (k == 4) {
    throw SceneError(path +
                     ": an N x 4 array's quaternion order is not guessed; give --columns "
                     "'{\"quat\": [0, 1, 2, 3]}' (columns of w, x, y, z: this one for scalar "
                     "first) or '{\"quat\": [3, 0, 1, 2]}' (scalar last)");
  } else {
    throw SceneError(path + ": an array of shape " + shape_text(h.shape) +
                     " needs --columns giving the columns of the time and the rotation, e.g. "
                     "'{\"time\": 0, \"quat\": [1, 2, 3, 4]}'");
  }
  std::unique_ptr<GivenTimes> given;
  if (!spec.has_time)
    given = std::make_unique<GivenTimes>(opt, path, "a .npy array without a \"time\" column");

  // Element (i, j) of the row-major flattening (j = r * 3 + c for matrices) is at
  // i * k + j in C order, and i + rows * f(j) in Fortran order, with f(j) = j for 2-D arrays
  // and f(r * 3 + c) = r + 3 * c for N x 3 x 3.
  auto fortran_column = [&](std::uint64_t j) { return matrices ? j / 3 + 3 * (j % 3) : j; };
  const std::uint64_t chunk_rows = std::max<std::uint64_t>(1, (1u << 16) / k);
  std::vector<char> raw(chunk_rows * k * item);
  std::vector<double> vals(chunk_rows * k);
  Builder out(path, opt, "row");
  Time first;
  double v[9];
  for (std::uint64_t r0 = 0; r0 < rows; r0 += chunk_rows) {
    const std::uint64_t n = std::min(chunk_rows, rows - r0);
    auto convert = [&](const char* src, std::uint64_t count, double* dst, std::uint64_t stride) {
      for (std::uint64_t e = 0; e < count; ++e) {
        if (item == 8) {
          std::memcpy(&dst[e * stride], src + e * 8, 8);
        } else {
          float f;
          std::memcpy(&f, src + e * 4, 4);
          dst[e * stride] = f;
        }
      }
    };
    if (!h.fortran) {
      if (file.read_at(raw.data(), n * k * item, data_at + r0 * k * item) != n * k * item)
        throw SceneError(path + ": the file became shorter while it was read");
      convert(raw.data(), n * k, vals.data(), 1);
    } else {
      for (std::uint64_t j = 0; j < k; ++j) {
        if (file.read_at(raw.data(), n * item, data_at + (fortran_column(j) * rows + r0) * item) !=
            n * item)
          throw SceneError(path + ": the file became shorter while it was read");
        convert(raw.data(), n, vals.data() + j, k);
      }
    }
    for (std::uint64_t i = 0; i < n; ++i) {
      const double* row = vals.data() + i * k;
      const long number = static_cast<long>(r0 + i + 1);
      auto value = [&](const ColumnSpec::Column& c) {
        const double x = row[c.index];
        if (!std::isfinite(x))
          fail(path, "row", number,
               "column " + std::to_string(c.index) + " is " + (std::isnan(x) ? "NaN" : "infinite") +
                   "; every value must be finite");
        return x;
      };
      for (std::size_t m = 0; m < spec.rotation.size(); ++m) v[m] = value(spec.rotation[m]);
      double t = 0.0;
      if (spec.has_time) {
        const double x = value(spec.time);
        const Time tt = split_time(x);
        if (out.size() == 0) {
          first = tt;
          out.set_t0(x);
        }
        t = tt.minus(first);
      } else {
        t = given->at(r0 + i, number, "row");
      }
      const so3::Quaternion q = rotation_of(spec, v, path, number, "row");
      if (spec.position.empty())
        out.add(t, q, number);
      else
        out.add(t, q, {value(spec.position[0]), value(spec.position[1]), value(spec.position[2])},
                number);
    }
  }
  if (given) given->check_count(rows);
  return out.finish();
}

}  // namespace rotviz::scene::log
