# A program that embeds apfield through its installed CMake package:
#   cmake -S examples/embed -B build/embed -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build/embed
cmake_minimum_required(VERSION 3.25)
project(apfield_embed LANGUAGES CXX)

find_package(apfield 0.1 REQUIRED)

add_executable(embed main.cpp)
target_link_libraries(embed PRIVATE apfield::report)
