#include "scene/log_reader.hpp"

#include "scene/scene_error.hpp"
#include "scene/user_text.hpp"
#include "so3/exp_log.hpp"
#include "so3/so3.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>

namespace rotviz::scene::log {

namespace {

// Chunk of one read(2); the line buffer holds kMaxLogLineBytes plus one chunk.
constexpr std::size_t kChunk = 1u << 16;

std::string num(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v + 0.0);
  return std::string(buf, res.ptr);
}

std::string quoted(std::string_view text) {
  return "\"" + printable_text(text, kQuotedChars) + "\"";
}

constexpr double kPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                               1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                               1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// Clinger's fast path: a plain decimal [+-]digits[.digits] (no exponent) whose digits, read as
// an integer m, are at most 2^53 with k <= 22 of them after the point is exactly m / 10^k
// rounded once (m and 10^k are exact doubles; IEEE division rounds correctly), so the result is
// what std::from_chars gives. scan_decimal reads one from p up to a space, a tab or the end and
// returns where it stopped; anything else (more digits, an exponent, nan, inf, text) returns
// nullptr for the general path. Source: W. D. Clinger, "How to read floating point numbers
// accurately", PLDI 1990.
const char* scan_decimal(const char* p, const char* end, double& out) {
  bool negative = false;
  if (p != end && (*p == '-' || *p == '+')) negative = *p++ == '-';
  std::uint64_t m = 0;
  int digits = 0, frac = 0;
  const char* start = p;
  while (p != end && static_cast<unsigned>(*p - '0') < 10u && digits < 19) {
    m = m * 10 + static_cast<unsigned>(*p++ - '0');
    ++digits;
  }
  const bool has_int = p != start;
  if (p != end && *p == '.') {
    ++p;
    const char* fs = p;
    while (p != end && static_cast<unsigned>(*p - '0') < 10u && digits < 19) {
      m = m * 10 + static_cast<unsigned>(*p++ - '0');
      ++digits;
    }
    frac = static_cast<int>(p - fs);
    if (frac == 0 && !has_int) return nullptr;
  } else if (!has_int) {
    return nullptr;
  }
  if ((p != end && *p != ' ' && *p != '\t') || m > (std::uint64_t{1} << 53) || frac > 22)
    return nullptr;
  const double v = static_cast<double>(m) / kPow10[frac];
  out = negative ? -v : v;
  return p;
}

bool fast_decimal(const char* p, const char* end, double& out) {
  return scan_decimal(p, end, out) == end;
}

}  // namespace

bool next_number(const char*& p, const char* end, double& v) {
  while (p != end && (*p == ' ' || *p == '\t')) ++p;
  const char* stop = scan_decimal(p, end, v);
  if (!stop) return false;
  p = stop;
  return true;
}

void fail(const std::string& file, const char* place, long number, const std::string& what) {
  throw SceneError(file + ", " + place + " " + std::to_string(number) + ": " + what);
}

File::File(const std::string& path, const FileOpener& open) : path_(path) {
  if (open) {
    fd_ = open(path);
  } else {
    do {
      fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    } while (fd_ < 0 && errno == EINTR);
    if (fd_ < 0) throw SceneError("cannot open " + path + ": " + std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || S_ISDIR(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw SceneError(path + " is a directory, not a log file");
  }
}

File::~File() {
  if (fd_ >= 0) ::close(fd_);
}

std::size_t File::read(char* out, std::size_t n) {
  for (;;) {
    const ssize_t got = ::read(fd_, out, n);
    if (got >= 0) return static_cast<std::size_t>(got);
    if (errno != EINTR) throw SceneError("cannot read " + path_ + ": " + std::strerror(errno));
  }
}

std::size_t File::read_at(char* out, std::size_t n, std::uint64_t offset) {
  std::size_t done = 0;
  while (done < n) {
    const ssize_t got = ::pread(fd_, out + done, n - done, static_cast<off_t>(offset + done));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw SceneError("cannot read " + path_ + ": " + std::strerror(errno));
    if (got == 0) break;
    done += static_cast<std::size_t>(got);
  }
  return done;
}

std::uint64_t File::size() const {
  struct stat st {};
  if (::fstat(fd_, &st) != 0)
    throw SceneError("cannot read " + path_ + ": " + std::strerror(errno));
  return static_cast<std::uint64_t>(st.st_size);
}

LineReader::LineReader(const std::string& path, const FileOpener& open)
    : file_(path, open), size_(file_.size()), buf_(new char[kMaxLogLineBytes + kChunk]) {}

bool LineReader::next(std::string_view& line) {
  for (;;) {
    const char* start = buf_.get() + begin_;
    const auto* nl = static_cast<const char*>(std::memchr(start, '\n', end_ - begin_));
    std::size_t len = 0;
    if (nl) {
      len = static_cast<std::size_t>(nl - start);
    } else if (eof_) {
      if (begin_ == end_) return false;
      len = end_ - begin_;
    } else {
      if (end_ - begin_ > kMaxLogLineBytes)
        fail(path(), "line", number_ + 1,
             "the line is longer than " + std::to_string(kMaxLogLineBytes) + " bytes");
      if (begin_ > 0) {  // keep the incomplete line at the front
        std::memmove(buf_.get(), start, end_ - begin_);
        end_ -= begin_;
        begin_ = 0;
      }
      const std::size_t got = file_.read(buf_.get() + end_, kMaxLogLineBytes + kChunk - end_);
      if (got == 0) eof_ = true;
      end_ += got;
      continue;
    }
    if (len > kMaxLogLineBytes)
      fail(path(), "line", number_ + 1,
           "the line is longer than " + std::to_string(kMaxLogLineBytes) + " bytes");
    line = std::string_view(start, len);
    begin_ += nl ? len + 1 : len;
    consumed_ += nl ? len + 1 : len;
    ++number_;
    if (number_ == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // a UTF-8 BOM
    // NUL or a byte >= 0x80 is rare in a log: only then the full checks. (u - 1) mod 256 >= 127
    // is exactly u == 0 or u >= 0x80; the loop has no branch, so the compiler vectorizes it.
    unsigned char unusual = 0;
    for (const char c : line)
      unusual |= static_cast<unsigned char>(static_cast<unsigned char>(c) - 1u) >= 127u;
    if (unusual) {
      if (line.find('\0') != std::string_view::npos)
        fail(path(), "line", number_, "a NUL byte: this is a binary file, not a text log");
      if (const std::size_t bad = first_invalid_utf8(line); bad != std::string_view::npos)
        fail(path(), "line", number_,
             "not valid UTF-8 (byte " + printable_char_at(line, bad) + " at column " +
                 std::to_string(bad + 1) + "): a binary file?");
    }
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return true;
  }
}

bool blank(std::string_view line) {
  return line.find_first_not_of(" \t") == std::string_view::npos;
}

std::string_view trim(std::string_view s) {
  const std::size_t a = s.find_first_not_of(" \t");
  if (a == std::string_view::npos) return {};
  const std::size_t b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

void split_ws(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i == n) break;
    const std::size_t s = i;
    while (i < n && line[i] != ' ' && line[i] != '\t') ++i;
    out.push_back(line.substr(s, i - s));
  }
}

void split_commas(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t s = 0;
  for (;;) {
    const std::size_t c = line.find(',', s);
    out.push_back(
        trim(line.substr(s, c == std::string_view::npos ? std::string_view::npos : c - s)));
    if (c == std::string_view::npos) return;
    s = c + 1;
  }
}

double number(std::string_view text, const std::string& file, long line, std::string_view what,
              const char* place) {
  const char* first = text.data();
  const char* last = first + text.size();
  double v = 0.0;
  if (fast_decimal(first, last, v)) return v;
  if (first != last && *first == '+') ++first;
  const auto res = std::from_chars(first, last, v);
  if (res.ptr != last || first == last ||
      (res.ec != std::errc() && res.ec != std::errc::result_out_of_range))
    fail(file, place, line, std::string(what) + " " + quoted(text) + " is not a number");
  if (res.ec == std::errc::result_out_of_range || std::isinf(v))
    fail(file, place, line,
         std::string(what) + " " + quoted(text) + " is infinite; every value must be finite");
  if (std::isnan(v))
    fail(file, place, line, std::string(what) + " is NaN; every value must be finite");
  return v;
}

Time time(std::string_view text, const std::string& file, long line, std::string_view what,
          const char* place) {
  // Plain decimals [+-]digits[.digits] with at most 18 integer digits: split exactly.
  std::size_t i = 0;
  const bool negative = !text.empty() && text[0] == '-';
  if (!text.empty() && (text[0] == '-' || text[0] == '+')) i = 1;
  const std::size_t digits_start = i;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
  const std::size_t int_digits = i - digits_start;
  std::size_t j = i;
  bool plain = int_digits > 0 && int_digits <= 18;
  if (plain && j < text.size()) {
    if (text[j] != '.') {
      plain = false;
    } else {
      ++j;
      while (j < text.size() && text[j] >= '0' && text[j] <= '9') ++j;
      plain = j == text.size();
    }
  }
  if (plain) {
    Time t;
    for (std::size_t k = digits_start; k < i; ++k)  // at most 18 digits: no overflow
      t.whole = t.whole * 10 + (text[k] - '0');
    t.digits = 0;
    if (i < text.size()) {
      // The fraction "0.xxxx", correctly rounded: units / 10^d is one correctly rounded division
      // of exact doubles while units < 10^15 < 2^53 (as in fast_decimal); from_chars beyond.
      const std::size_t d = text.size() - i - 1;
      if (d >= 1 && d <= 18) {
        for (std::size_t k = i + 1; k < text.size(); ++k) t.units = t.units * 10 + (text[k] - '0');
        t.digits = static_cast<int>(d);
      } else {
        t.digits = -1;
      }
      if (d >= 1 && d <= 15) {
        t.frac = static_cast<double>(t.units) / kPow10[d];
      } else {
        const std::string frac = "0" + std::string(text.substr(i));
        std::from_chars(frac.data(), frac.data() + frac.size(), t.frac);
      }
    }
    if (negative) {
      t.whole = -t.whole;
      t.frac = -t.frac;
      t.units = -t.units;
    }
    return t;
  }
  return split_time(number(text, file, line, what, place));
}

double Time::minus(const Time& earlier) const {
  const auto w = static_cast<double>(whole - earlier.whole);
  if (digits >= 0 && digits == earlier.digits) {
    static constexpr double kPow10[19] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8, 1e9,
                                          1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18};
    // |units| < 1e18: the difference fits; one rounding in the division, one in the sum.
    return w + static_cast<double>(units - earlier.units) / kPow10[digits];
  }
  return w + (frac - earlier.frac);
}

Time split_time(double v) {
  if (!(std::abs(v) < 9e18)) return {0, v};
  Time t;
  t.whole = static_cast<std::int64_t>(std::trunc(v));
  t.frac = v - static_cast<double>(t.whole);
  return t;
}

so3::Quaternion quat(double w, double x, double y, double z, const std::string& file, long line,
                     const char* place) {
  // Direct sum of squares: no overflow or underflow matters, as only norms within 1e-2 of 1 pass
  // (and NaN or inf fails the test below).
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  if (!(std::abs(n - 1.0) <= kLogQuatNormTolerance))
    fail(file, place, line,
         "the quaternion [w, x, y, z] = [" + num(w) + ", " + num(x) + ", " + num(y) + ", " +
             num(z) + "] has norm " + num(n) +
             "; a rotation needs | |q| - 1 | <= " + num(kLogQuatNormTolerance));
  return {w / n, x / n, y / n, z / n};
}

so3::Quaternion matrix(const double (&m)[9], const std::string& file, long line,
                       const char* place) {
  so3::Matrix3 M;
  for (int k = 0; k < 9; ++k) M(k / 3, k % 3) = m[k];
  const so3::RotationCheck c = so3::check(M, kLogMatrixTolerance);
  if (!c.is_rotation)
    fail(file, place, line,
         "the matrix is not a rotation: ||R^T R - I||_F = " + num(c.orthogonality_error) +
             ", det = " + num(c.determinant) +
             " (needs ||R^T R - I||_F <= " + num(kLogMatrixTolerance) + " and det > 0)");
  return so3::from_matrix(so3::project(M));
}

so3::Quaternion rotvec(double x, double y, double z) {
  return so3::from_rotvec({x, y, z});
}

so3::Quaternion euler(double a, double b, double c, const so3::Sequence& seq) {
  return so3::from_matrix(so3::euler_to_matrix({a, b, c}, seq));
}

Builder::Builder(std::string file, const LogOptions& opt, const char* place)
    : strict_(opt.strict), positions_(opt.positions), max_samples_(opt.max_samples), place_(place) {
  log_.file = std::move(file);
}

bool Builder::accept(double t, long line) {
  if (!log_.times.empty()) {
    const double prev = log_.times.back();
    if (t < prev)
      fail(log_.file, place_, line,
           "time goes backwards: " + num(t) + " s after the first sample, before " + place_ + " " +
               std::to_string(log_.lines.back()) + "'s " + num(prev) +
               " s (a log's times must increase)");
    if (t == prev) {
      const std::string what = "the time of " + std::string(place_) + " " + std::to_string(line) +
                               " repeats " + place_ + " " + std::to_string(log_.lines.back()) +
                               "'s (" + num(t) + " s after the first sample)";
      if (strict_) fail(log_.file, place_, line, what + "; strict: a repeated time is an error");
      if (log_.warnings.size() < kMaxLogWarnings)
        log_.warnings.push_back(printable_text(log_.file + ", " + place_ + " " +
                                               std::to_string(line) + ": warning: " + what +
                                               ": the first of the two is kept"));
      else
        ++dropped_warnings_;
      return false;
    }
  }
  if (log_.times.size() >= max_samples_)
    fail(log_.file, place_, line,
         "more than " + std::to_string(max_samples_) + " samples (the limit of a log)");
  return true;
}

void Builder::add(double t, const so3::Quaternion& q, long line) {
  if (!accept(t, line)) return;
  so3::Quaternion s = q;
  if (!log_.rotations.empty()) {
    const so3::Quaternion& p = log_.rotations.back();
    if (p.w * s.w + p.x * s.x + p.y * s.y + p.z * s.z < 0.0) s = {-s.w, -s.x, -s.y, -s.z};
  }
  log_.times.push_back(t);
  log_.rotations.push_back(s);
  log_.lines.push_back(line);
}

void Builder::reserve(std::uint64_t done, std::uint64_t total) {
  if (done == 0 || total <= done) return;
  const double estimate =
      static_cast<double>(size()) * static_cast<double>(total) / static_cast<double>(done) * 1.05 +
      64.0;
  const auto n = static_cast<std::size_t>(std::min(estimate, static_cast<double>(max_samples_)));
  log_.times.reserve(n);
  log_.rotations.reserve(n);
  log_.lines.reserve(n);
  if (!log_.positions.empty()) log_.positions.reserve(n);
}

void Builder::add(double t, const so3::Quaternion& q, const so3::Vector3& p, long line) {
  if (!positions_) return add(t, q, line);
  const std::size_t before = log_.times.size();
  add(t, q, line);
  if (log_.times.size() != before) log_.positions.push_back(p);
}

OrientationLog Builder::finish() {
  if (log_.times.empty()) throw SceneError(log_.file + " holds no sample: an empty file?");
  if (dropped_warnings_ > 0)
    log_.warnings.push_back(printable_text(log_.file +
                                           ": warning: " + std::to_string(dropped_warnings_) +
                                           " more repeated times, each dropped the same way"));
  return std::move(log_);
}

GivenTimes::GivenTimes(const LogOptions& opt, const std::string& file, const char* what)
    : file_(file), times_file_(opt.times_file), rate_(opt.rate) {
  if (times_file_.empty()) {
    if (!(rate_ > 0.0) || !std::isfinite(rate_))
      throw SceneError(file + ": " + what +
                       " has no times; give a times file (--times FILE) or a rate (--rate HZ)");
    return;
  }
  LineReader lines(times_file_, opt.open);
  std::string_view line;
  Time first;
  std::vector<std::string_view> fields;
  while (lines.next(line)) {
    const std::string_view t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    split_ws(t, fields);
    if (fields.size() != 1)
      fail(times_file_, "line", lines.number(),
           "expected one time a line, got " + std::to_string(fields.size()) + " values");
    const Time v = time(fields[0], times_file_, lines.number(), "the time");
    if (times_.empty()) first = v;
    if (times_.size() >= opt.max_samples)
      fail(times_file_, "line", lines.number(),
           "more than " + std::to_string(opt.max_samples) + " times (the limit of a log)");
    times_.push_back(v.minus(first));
  }
  if (times_.empty()) throw SceneError(times_file_ + " holds no time: an empty file?");
}

double GivenTimes::at(std::size_t i, long line, const char* place) const {
  if (times_file_.empty()) return static_cast<double>(i) / rate_;
  if (i >= times_.size())
    fail(file_, place, line,
         "a sample beyond the " + std::to_string(times_.size()) + " times of " + times_file_);
  return times_[i];
}

void GivenTimes::check_count(std::size_t count) const {
  if (!times_file_.empty() && count != times_.size())
    throw SceneError(file_ + " holds " + std::to_string(count) + " samples but " + times_file_ +
                     " holds " + std::to_string(times_.size()) + " times; they must match");
}

}  // namespace rotviz::scene::log
