# Unity build (HAWSER_UNITY_BUILD): the sources of a target compiled HAWSER_UNITY_BATCH_SIZE at a
# time as one translation unit, so that the headers and the template code they share (CLI11's
# above all, then fmt's and Eigen's) are compiled once per batch instead of once per source.
# What it saves: docs/performance.md, "Build time". The sources of one batch share a translation
# unit, so the names a source keeps to itself (anonymous namespace, static) must differ from the
# other sources' of the same layer: a clash is a compile error, fixed by a more specific name or
# by the shared definition the two copies should have been. The asan and fuzz presets build
# source by source, which keeps every source compiling on its own includes.
function(hawser_unity_build target)
    if(HAWSER_UNITY_BUILD)
        set_target_properties(${target} PROPERTIES UNITY_BUILD ON
                                                   UNITY_BUILD_BATCH_SIZE ${HAWSER_UNITY_BATCH_SIZE})
    endif()
endfunction()
