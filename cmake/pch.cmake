# Precompiled headers (HAWSER_PCH): the third-party headers that most translation units of a
# target include, parsed once per target instead of once per source. What each costs and saves:
# docs/performance.md, "Build time". Only third-party headers: hawser's own headers change too
# often for a precompiled header to pay.

# Most of the library's sources (core/vec.hpp brings Eigen/Dense to 46 of 63, fmt is in 52,
# catenary.hpp's small_vector in 17) and the standard headers they all use.
set(hawser_pch_library
    <algorithm> <array> <cmath> <functional> <memory> <optional> <span> <stdexcept> <string>
    <string_view> <vector>
    <Eigen/Dense> <boost/container/small_vector.hpp> <fmt/format.h>)
# The tests: GoogleTest in every source.
set(hawser_pch_tests <gtest/gtest.h>)

# hawser_precompile_headers(TARGET PRIVATE HEADER...): TARGET's sources are compiled with
# HEADERs precompiled, when HAWSER_PCH is on; hawser_precompile_headers(TARGET REUSE_FROM OTHER):
# with OTHER's precompiled header (OTHER has the same compile flags).
function(hawser_precompile_headers target)
    if(HAWSER_PCH)
        target_precompile_headers(${target} ${ARGN})
    endif()
endfunction()

# ccache caches sources compiled with a precompiled header only with -fpch-preprocess (GCC) and
# CCACHE_SLOPPINESS=pch_defines,time_macros; without them it compiles every such source again.
if(HAWSER_PCH AND CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache"
   AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-fpch-preprocess)
endif()
