# A tiny OMPL program outside this project: it finds the installed package and links ompl::glider.
cmake_minimum_required(VERSION 3.16)
project(ompl_glider_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ompl_glider REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE ompl::glider)
