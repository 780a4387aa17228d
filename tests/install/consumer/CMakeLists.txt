# A separate project that uses an installed takt the way a user's project would.
cmake_minimum_required(VERSION 3.25)
project(takt_consumer LANGUAGES CXX)
find_package(takt REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE takt::takt)
