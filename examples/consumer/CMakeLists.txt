# An outside project that uses the installed lfrc package (CI builds it against `cmake --install`).
cmake_minimum_required(VERSION 3.18)
project(lfrc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(lfrc REQUIRED)
add_executable(readme_demo ../readme_demo.cpp)
target_link_libraries(readme_demo PRIVATE lfrc::lfrc)
