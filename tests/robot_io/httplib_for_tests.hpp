#pragma once
// Eigen first: httplib.h pulls in <resolv.h>, whose `_res` macro breaks
// Eigen headers included after it.
#include <Eigen/Core>

// httplib.h with the macros Debian's libcpp-httplib.so was built with (see
// robot_io/CMakeLists.txt): every file including it must agree.
#ifndef CPPHTTPLIB_OPENSSL_SUPPORT
#define CPPHTTPLIB_OPENSSL_SUPPORT
#endif
#ifndef CPPHTTPLIB_ZLIB_SUPPORT
#define CPPHTTPLIB_ZLIB_SUPPORT
#endif
#ifndef CPPHTTPLIB_BROTLI_SUPPORT
#define CPPHTTPLIB_BROTLI_SUPPORT
#endif
#include <httplib.h>
