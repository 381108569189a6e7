cmake_minimum_required(VERSION 3.18)
project(lfrc VERSION 0.2.0 DESCRIPTION "Low-order Linear Fractional Representations of symbolic parametric matrices"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
include(GNUInstallDirs)

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac cln)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# What leaves lfrc: MAT-files (libmatio), the form tree (Graphviz), the compare plot (cairo).
pkg_check_modules(OUTPUT_LIBS REQUIRED IMPORTED_TARGET matio libgvc cairo)

set(LFRC_WARNINGS -Wall -Wextra -Wshadow)

# Sanitizer build (run.sh test runs the whole suite once under it) and the reader's fuzzer (clang).
option(LFRC_SANITIZE "build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LFRC_FUZZ "build the libFuzzer harness of the readers (needs clang)" OFF)
# shift-base is left out: CLN's inline cl_RA(int) tags a fixnum by shifting it, negative values too
# (well-defined since C++20, undefined in C++17); Eigen makes Scalar(-1) of rationals in its LUs.
if(LFRC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=shift-base -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -O1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LFRC_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=shift-base -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
set(LFRC_INCLUDE_DIR ${CMAKE_INSTALL_INCLUDEDIR}/lfrc)
# Headers are included as <lfrc/cas/model.hpp>, <lfrc/lfrc.hpp> (the umbrella, realize/lfrc.hpp), in
# the tree as installed: build/include/lfrc links to the source folders, so no generic folder name
# (cas/, reduce/) is an include root.
set(LFRC_BUILD_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${LFRC_BUILD_INCLUDE}/lfrc)
foreach(link cas reduce realize realize/lfrc.hpp)
  get_filename_component(name ${link} NAME)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${link} ${LFRC_BUILD_INCLUDE}/lfrc/${name} SYMBOLIC)
endforeach()

# The layers build on each other one way: cas/ (expressions, models) knows nothing of LFRs;
# reduce/ (symbolic rewriting to a form) uses cas/; realize/ (LFR objects, checks, the driver) uses
# both; the program realize/cli/ sits on top and is the only user of CLI11.
function(lfrc_layer name)
  cmake_parse_arguments(LAYER "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} STATIC ${LAYER_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${LFRC_BUILD_INCLUDE}>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PUBLIC ${LAYER_PUBLIC} PRIVATE ${LAYER_PRIVATE})
  target_compile_options(${name} PRIVATE ${LFRC_WARNINGS})
endfunction()

file(GLOB CAS_SOURCES CONFIGURE_DEPENDS cas/*.cpp)
lfrc_layer(lfrc_cas SOURCES ${CAS_SOURCES} PUBLIC PkgConfig::GINAC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)

file(GLOB REDUCE_SOURCES CONFIGURE_DEPENDS reduce/*.cpp reduce/internal/*.cpp)
lfrc_layer(lfrc_reduce SOURCES ${REDUCE_SOURCES} PUBLIC lfrc_cas)

# The system's LAPACK: the accuracy check solves as NumPy and Octave do (their gesv).
find_package(LAPACK REQUIRED)
file(GLOB REALIZE_SOURCES CONFIGURE_DEPENDS realize/lfr/*.cpp realize/check/*.cpp realize/driver/*.cpp)
lfrc_layer(lfrc_realize SOURCES ${REALIZE_SOURCES} PUBLIC lfrc_reduce PRIVATE LAPACK::LAPACK)

file(GLOB OUTPUT_SOURCES CONFIGURE_DEPENDS realize/export/*.cpp realize/draw/*.cpp)
lfrc_layer(lfrc_output SOURCES ${OUTPUT_SOURCES} PUBLIC lfrc_realize PRIVATE PkgConfig::OUTPUT_LIBS)

# lfrc::lfrc: the whole library.
add_library(lfrc_library INTERFACE)
target_link_libraries(lfrc_library INTERFACE lfrc_realize lfrc_output)
set_target_properties(lfrc_library PROPERTIES EXPORT_NAME lfrc)
add_library(lfrc::lfrc ALIAS lfrc_library)

# The reports (text and the JSON schema) of the program, shared with the Python module; not installed.
add_library(lfrc_report STATIC realize/report/report.cpp)
target_link_libraries(lfrc_report PUBLIC lfrc_output nlohmann_json::nlohmann_json)
target_compile_options(lfrc_report PRIVATE ${LFRC_WARNINGS})

add_executable(lfrc realize/cli/main.cpp realize/cli/distributed.cpp)
target_link_libraries(lfrc PRIVATE lfrc_report CLI11::CLI11)
target_compile_options(lfrc PRIVATE ${LFRC_WARNINGS})
target_compile_definitions(lfrc PRIVATE LFRC_VERSION="${PROJECT_VERSION}")
# Under mpirun the ranks share realize's searches (Open MPI, Debian's libopenmpi-dev); only the
# program links MPI, the library stays free of it (realize::Distribution is its interface).
option(LFRC_MPI "share the searches of the program over MPI ranks when MPI is found" ON)
if(LFRC_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API of MPI, not its removed C++ bindings
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(lfrc PRIVATE MPI::MPI_CXX)
  target_compile_definitions(lfrc PRIVATE LFRC_WITH_MPI)
endif()

add_executable(lfrc-bench tests/benchmark.cpp tests/benchmark_scaling.cpp tests/benchmark_parameters.cpp
                          tests/benchmark_models.cpp)
target_link_libraries(lfrc-bench PRIVATE lfrc_realize)
target_compile_options(lfrc-bench PRIVATE ${LFRC_WARNINGS})
target_compile_definitions(lfrc-bench PRIVATE LFRC_EXAMPLES="${CMAKE_CURRENT_SOURCE_DIR}/examples"
                                              LFRC_MODELS="${CMAKE_CURRENT_SOURCE_DIR}/tests/models")
target_include_directories(lfrc-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The Python module `lfrc` (pybind11), when pybind11 is found; run.sh passes Debian's python3.
option(LFRC_PYTHON "build the Python module when pybind11 is found" ON)
set(LFRC_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING "where cmake --install puts the Python module")
if(LFRC_PYTHON AND NOT LFRC_SANITIZE AND NOT LFRC_FUZZ)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
if(pybind11_FOUND)
  pybind11_add_module(lfrc_python NO_EXTRAS realize/python/module.cpp)
  set_target_properties(lfrc_python PROPERTIES OUTPUT_NAME lfrc LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  target_link_libraries(lfrc_python PRIVATE lfrc_report)
  install(TARGETS lfrc_python LIBRARY DESTINATION ${LFRC_PYTHON_INSTALL_DIR})
endif()

if(LFRC_FUZZ)
  add_executable(lfrc-fuzz-reader tests/fuzz/fuzz_reader.cpp)
  target_link_libraries(lfrc-fuzz-reader PRIVATE lfrc_cas -fsanitize=fuzzer)
  # The C++ Model builders: programs of builder calls, then the checks a realization starts with.
  add_executable(lfrc-fuzz-model tests/fuzz/fuzz_model.cpp)
  target_link_libraries(lfrc-fuzz-model PRIVATE lfrc_cas -fsanitize=fuzzer)
  # The export writers alone (the script and the escapes), not the whole library under the fuzzer.
  add_executable(lfrc-fuzz-export tests/fuzz/fuzz_export.cpp realize/export/escape.cpp realize/export/matlab.cpp
                                  realize/lfr/lfr.cpp)
  target_link_libraries(lfrc-fuzz-export PRIVATE lfrc_cas LAPACK::LAPACK -fsanitize=fuzzer)
endif()

# --- C++ examples (examples/*.cpp), built here and run by the test suite ---
file(GLOB EXAMPLE_SOURCES CONFIGURE_DEPENDS examples/*.cpp)
foreach(source ${EXAMPLE_SOURCES})
  get_filename_component(example ${source} NAME_WE)
  add_executable(example_${example} ${source})
  target_link_libraries(example_${example} PRIVATE lfrc::lfrc)
  target_compile_options(example_${example} PRIVATE ${LFRC_WARNINGS})
  target_compile_definitions(example_${example} PRIVATE LFRC_EXAMPLES="${CMAKE_CURRENT_SOURCE_DIR}/examples")
endforeach()

# --- Installation: libraries, public headers (not reduce/internal), the program, CMake and pkg-config files ---
include(CMakePackageConfigHelpers)
install(TARGETS lfrc_cas lfrc_reduce lfrc_realize lfrc_output lfrc_library EXPORT lfrcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS lfrc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir cas reduce realize/lfr realize/check realize/driver realize/export realize/draw)
  file(GLOB headers ${dir}/*.hpp ${dir}/*.inc)
  install(FILES ${headers} DESTINATION ${LFRC_INCLUDE_DIR}/${dir})
endforeach()
install(FILES realize/lfrc.hpp DESTINATION ${LFRC_INCLUDE_DIR})
install(EXPORT lfrcTargets NAMESPACE lfrc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lfrc)
configure_package_config_file(cmake/lfrcConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/lfrcConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lfrc)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lfrcConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lfrcConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/lfrcConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lfrc)
configure_file(cmake/lfrc.pc.in ${CMAKE_CURRENT_BINARY_DIR}/lfrc.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lfrc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

option(LFRC_TESTS "build the unit tests" ON)
if(LFRC_TESTS)
  # The Python the README's commands run with: the one the module is built for (none: those lines wait).
  if(pybind11_FOUND)
    set(LFRC_TEST_PYTHON ${Python_EXECUTABLE})
  else()
    set(LFRC_TEST_PYTHON "")
  endif()
  find_package(Catch2 2 REQUIRED)
  enable_testing()
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS tests/cas_*.cpp tests/reduce_*.cpp tests/realize_*.cpp tests/cli_*.cpp
       tests/conformance_*.cpp tests/docs_*.cpp)
  add_executable(lfrc-tests tests/main.cpp tests/benchmark_models.cpp ${TEST_SOURCES})
  target_link_libraries(lfrc-tests PRIVATE lfrc_report PkgConfig::OUTPUT_LIBS Catch2::Catch2)
  target_compile_options(lfrc-tests PRIVATE ${LFRC_WARNINGS})
  target_include_directories(lfrc-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # tests/support.hpp
  target_compile_definitions(lfrc-tests PRIVATE
    LFRC_EXAMPLES="${CMAKE_CURRENT_SOURCE_DIR}/examples"
    LFRC_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    LFRC_BINARY="$<TARGET_FILE:lfrc>"
    LFRC_PYTHON="${LFRC_TEST_PYTHON}")
  add_dependencies(lfrc-tests lfrc)
  include(Catch)
  catch_discover_tests(lfrc-tests)
  foreach(source ${EXAMPLE_SOURCES})
    get_filename_component(example ${source} NAME_WE)
    add_test(NAME example_${example} COMMAND example_${example})
  endforeach()
  # Python's unittest: the module against the command line; the exports read by SciPy and run by Octave.
  if(pybind11_FOUND)
    foreach(suite module system exports interconnection fuzz)
      add_test(NAME python_${suite} COMMAND ${Python_EXECUTABLE} -m unittest -v test_${suite}
               WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests/python)
      set_tests_properties(python_${suite} PROPERTIES ENVIRONMENT
        "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LFRC_BINARY=$<TARGET_FILE:lfrc>;LFRC_EXAMPLES=${CMAKE_CURRENT_SOURCE_DIR}/examples;LFRC_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
    endforeach()
  endif()
endif()
