#------------------------------------------------------------------------------
# rotatingGranularInterFoam test suite (CTest)
#
# Every test is a bash script run from a fresh scratch directory with the
# project's environment (etc/bashrc) already sourced by ../Alltest. A script
# passes by exiting 0; it prints what it measured against which tolerance.
#
#     rgif_test(<name> <script> [TIMEOUT s] [LABELS l...] [PROCESSORS n])
#------------------------------------------------------------------------------
cmake_minimum_required(VERSION 3.16)
project(rotatingGranularInterFoamTests NONE)
enable_testing()

set(RGIF_SCRATCH "${CMAKE_BINARY_DIR}/scratch")

function(rgif_test name script)
    cmake_parse_arguments(T "" "TIMEOUT;PROCESSORS" "LABELS" ${ARGN})
    if(NOT T_TIMEOUT)
        set(T_TIMEOUT 600)
    endif()
    if(NOT T_PROCESSORS)
        set(T_PROCESSORS 1)
    endif()
    set(dir "${RGIF_SCRATCH}/${name}")
    add_test(NAME ${name}
        COMMAND bash -c "rm -rf '${dir}' && mkdir -p '${dir}' && cd '${dir}' && exec bash '${CMAKE_CURRENT_SOURCE_DIR}/${script}'")
    set_tests_properties(${name} PROPERTIES
        TIMEOUT ${T_TIMEOUT}
        PROCESSORS ${T_PROCESSORS}
        LABELS "${T_LABELS}"
        ENVIRONMENT "RGIF_TESTS=${PROJECT_SOURCE_DIR};RGIF_TEST_NAME=${name}")
endfunction()

# Each area lists its tests in its own CMakeLists.txt: the libraries' and
# the application's tests in src/<library>/ and applications/<application>/
# (mirroring the source tree), the tools', cases' and platform's at the top
# (drumCase, foamRun, platform, ...)
file(GLOB areaLists RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
    "*/CMakeLists.txt" "src/*/CMakeLists.txt" "applications/*/CMakeLists.txt")
foreach(list ${areaLists})
    get_filename_component(area "${list}" DIRECTORY)
    add_subdirectory(${area})
endforeach()
