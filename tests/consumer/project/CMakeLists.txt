# A project outside the xilight tree that uses the installed package, as an
# engine would. Built and run by tests/consumer/run_consumer.cmake.
cmake_minimum_required(VERSION 3.25)
project(xilight_consumer LANGUAGES CXX)

find_package(xilight CONFIG REQUIRED COMPONENTS graph)

add_executable(consumer main.cpp)
# The example calls vkCmdDraw itself, so it links the loader; the graph does not need it.
target_link_libraries(consumer PRIVATE xilight::graph Vulkan::Vulkan)
