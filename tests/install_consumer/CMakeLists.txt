# A project outside the auvtune tree that uses the installed package.
cmake_minimum_required(VERSION 3.25)
project(auvtune_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
add_compile_options(-ffp-contract=off -march=x86-64-v3 -mno-fma)
find_package(auvtune 0.2 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE auvtune::closed_loop)
