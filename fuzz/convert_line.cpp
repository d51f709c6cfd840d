// Fuzz target: `rotviz convert`'s JSON Lines input, split into lines at '\n' as the stream
// converter splits it, each line converted to every kind and all 24 Euler sequences, in radians
// and in degrees. convert_line answers every line with exactly one line and never throws; the
// answer is one strict RFC 8259 JSON text in valid UTF-8 whatever the input bytes (issue 18). A
// crash, a hang, a sanitizer finding or an answer that breaks that property (abort) is a bug.
#include "app/convert/convert_line.hpp"
#include "strict_json.hpp"

#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rotviz::convert;
  static const Request request = parse_kinds(
      "matrix,quat,rotvec,axis-angle,euler:XYZ,euler:XZY,euler:YXZ,euler:YZX,euler:ZXY,"
      "euler:ZYX,euler:XYX,euler:XZX,euler:YXY,euler:YZY,euler:ZXZ,euler:ZYZ,euler:xyz,"
      "euler:xzy,euler:yxz,euler:yzx,euler:zxy,euler:zyx,euler:xyx,euler:xzx,euler:yxy,"
      "euler:yzy,euler:zxz,euler:zyz");
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  long number = 0;
  for (size_t start = 0; start <= input.size();) {
    const size_t nl = input.find('\n', start);
    const size_t end = nl == std::string_view::npos ? input.size() : nl;
    const std::string_view line = input.substr(start, end - start);
    ++number;
    for (const bool degrees : {false, true}) {
      Options options;
      options.degrees = degrees;
      std::string out;
      convert_line(line, number, request, options, out);
      // One line, ending in its only newline, that a strict JSON parser accepts.
      if (out.empty() || out.back() != '\n' || out.find('\n') != out.size() - 1) std::abort();
      if (!rotviz::fuzz::StrictJson::accepts(std::string_view(out).substr(0, out.size() - 1)))
        std::abort();
      if (out.find('\r') != std::string::npos) std::abort();
    }
    if (nl == std::string_view::npos) break;
    start = nl + 1;
  }
  return 0;
}
