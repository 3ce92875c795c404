#pragma once
// Eigen first: httplib.h pulls in <resolv.h>, whose `_res` macro breaks
// Eigen headers included after it.
#include <Eigen/Core>

// httplib.h: the cp_httplib target carries the CPPHTTPLIB_* macros Debian's
// libcpp-httplib.so was built with (top-level CMakeLists.txt).
#include <httplib.h>
