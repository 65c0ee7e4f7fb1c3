# Smoke test of every tutorial (tutorials/rotatingGranularInterFoam/<case>
# with an Allrun): a copy runs its own Allrun for a few time steps; it must
# mesh, start, finish and stay bounded (smoke.sh). One test per case,
# tutorials.smoke.<case>; a new tutorial is picked up when CMake re-runs.
file(GLOB rgifTutorialAllruns
    "${CMAKE_CURRENT_SOURCE_DIR}/../../tutorials/rotatingGranularInterFoam/*/Allrun")
foreach(allrun ${rgifTutorialAllruns})
    get_filename_component(dir "${allrun}" DIRECTORY)
    get_filename_component(case "${dir}" NAME)
    # the cases whose Allrun runs in parallel use 2 processes
    file(STRINGS "${dir}/Allrun" parallelLines
        REGEX "^ *(runParallel|foamRun .*-parallel)")
    if(parallelLines)
        rgif_test(tutorials.smoke.${case} smoke.sh TIMEOUT 300
            LABELS tutorials quick parallel PROCESSORS 2)
    else()
        rgif_test(tutorials.smoke.${case} smoke.sh TIMEOUT 300
            LABELS tutorials quick)
    endif()
endforeach()
