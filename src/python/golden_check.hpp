#pragma once
// The pytest plugin's C++ (rotviz/pytest.py): an image checked against its golden exactly as
// `rotviz test` checks a figure (suite/golden_comparison), the golden written atomically on
// --rotviz-update, and the run's index.html by `rotviz test`'s own report writer
// (suite/report_html).
#include <pybind11/pybind11.h>

namespace rotviz::python {

/// Adds _GoldenCheck, _check_golden and _golden_report to the module.
void bind_golden_check(pybind11::module_& m);

}  // namespace rotviz::python
