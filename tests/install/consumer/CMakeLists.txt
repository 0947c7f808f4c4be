# A project outside the alidade tree that uses the installed package:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.25)
project(alidade_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(alidade 0.1 REQUIRED)
add_executable(line_fit line_fit.cpp)
target_link_libraries(line_fit PRIVATE alidade::lsq)
