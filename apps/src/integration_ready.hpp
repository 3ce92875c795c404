#pragma once
// The operator loop (scene, session, sim/demo/run/replay) needs every module;
// while one is missing from the build those files compile to nothing.
#if defined(CP_HAVE_EVAL) && defined(CP_HAVE_PLANNING) && defined(CP_HAVE_PERCEPTION) && \
    defined(CP_HAVE_ROBOT_IO) && defined(CP_HAVE_SIM) && defined(CP_HAVE_CONTROL)
#define CP_INTEGRATION_READY 1
#else
#define CP_INTEGRATION_READY 0
#endif
