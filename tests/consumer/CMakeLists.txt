# An outside project that uses an installed safegym exactly as a user would. It sets no C++ standard and no
# include path of its own: the exported safegym::safegym and safegym::video targets must bring everything.
cmake_minimum_required(VERSION 3.25)
project(safegym_consumer LANGUAGES CXX)

find_package(safegym REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE safegym::safegym safegym::video)
