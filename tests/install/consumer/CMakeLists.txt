# A separate project that uses an installed Poise the way a studio's tool would.
cmake_minimum_required(VERSION 3.20)
project(poise_consumer LANGUAGES C)
find_package(Poise 0.1 REQUIRED)
add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE Poise::poise)
set_target_properties(consumer PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
