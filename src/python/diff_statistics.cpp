#include "python/diff_statistics.hpp"

namespace rotviz::python {

pybind11::dict diff_statistics(const DiffResult& d) {
  pybind11::dict s;
  s["same_size"] = d.same_size;
  s["identical"] = d.identical;
  s["largest"] = d.largest;
  s["beyond"] = d.beyond;
  s["fraction"] = d.fraction;
  s["rms"] = d.rms;
  s["passed"] = d.pass;
  return s;
}

}  // namespace rotviz::python
