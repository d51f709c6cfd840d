// Fuzz target: one line of `rotviz convert`'s JSON Lines input, converted to every kind and all
// 24 Euler sequences, in radians and in degrees, exactly as the stream converter does it.
// convert_line answers every input with one line and never throws; a crash, a hang or a
// sanitizer finding is a bug.
#include "app/convert/convert_line.hpp"

#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rotviz::convert;
  static const Request request = parse_kinds(
      "matrix,quat,rotvec,axis-angle,euler:XYZ,euler:XZY,euler:YXZ,euler:YZX,euler:ZXY,"
      "euler:ZYX,euler:XYX,euler:XZX,euler:YXY,euler:YZY,euler:ZXZ,euler:ZYZ,euler:xyz,"
      "euler:xzy,euler:yxz,euler:yzx,euler:zxy,euler:zyx,euler:xyx,euler:xzx,euler:yxy,"
      "euler:yzy,euler:zxz,euler:zyz");
  const std::string_view line(reinterpret_cast<const char*>(data), size);
  for (const bool degrees : {false, true}) {
    Options options;
    options.degrees = degrees;
    std::string out;
    convert_line(line, 1, request, options, out);
  }
  return 0;
}
