# A project that uses an installed fuzzymorph, as a user's would.
cmake_minimum_required(VERSION 3.25)
project(fuzzymorph_consumer LANGUAGES CXX)

find_package(fuzzymorph 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fuzzymorph::fuzzymorph)
