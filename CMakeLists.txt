cmake_minimum_required(VERSION 3.18)
project(lfrc VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac cln)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# cas/ knows nothing of LFRs; reduce/ builds on cas/; realize/ on both (NOTES: one-way layers).
file(GLOB CAS_SOURCES CONFIGURE_DEPENDS cas/*.cpp)
add_library(lfrc_cas STATIC ${CAS_SOURCES})
target_include_directories(lfrc_cas PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lfrc_cas PUBLIC PkgConfig::GINAC nlohmann_json::nlohmann_json)

file(GLOB REDUCE_SOURCES CONFIGURE_DEPENDS reduce/*.cpp)
add_library(lfrc_reduce STATIC ${REDUCE_SOURCES})
target_link_libraries(lfrc_reduce PUBLIC lfrc_cas Eigen3::Eigen)

file(GLOB REALIZE_SOURCES CONFIGURE_DEPENDS realize/*.cpp)
list(REMOVE_ITEM REALIZE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/realize/main.cpp)
add_library(lfrc_realize STATIC ${REALIZE_SOURCES})
target_link_libraries(lfrc_realize PUBLIC lfrc_reduce)

add_executable(lfrc realize/main.cpp)
target_link_libraries(lfrc PRIVATE lfrc_realize CLI11::CLI11)

add_executable(lfrc-bench tests/benchmark.cpp)
target_link_libraries(lfrc-bench PRIVATE lfrc_realize)
target_compile_definitions(lfrc-bench PRIVATE LFRC_EXAMPLES="${CMAKE_CURRENT_SOURCE_DIR}/examples")

option(LFRC_TESTS "build the unit tests" ON)
if(LFRC_TESTS)
  find_package(Catch2 2 REQUIRED)
  enable_testing()
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS tests/cas_*.cpp tests/reduce_*.cpp tests/realize_*.cpp tests/cli_*.cpp)
  add_executable(lfrc-tests tests/main.cpp ${TEST_SOURCES})
  target_link_libraries(lfrc-tests PRIVATE lfrc_realize Catch2::Catch2)
  target_compile_definitions(lfrc-tests PRIVATE
    LFRC_EXAMPLES="${CMAKE_CURRENT_SOURCE_DIR}/examples"
    LFRC_BINARY="$<TARGET_FILE:lfrc>")
  add_dependencies(lfrc-tests lfrc)
  include(Catch)
  catch_discover_tests(lfrc-tests)
endif()
