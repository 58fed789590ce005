# A project outside the xilight tree that uses the installed package, as an
# engine would. Built and run by tests/consumer/run_consumer.cmake.
cmake_minimum_required(VERSION 3.25)
project(xilight_consumer LANGUAGES CXX)

find_package(xilight CONFIG REQUIRED COMPONENTS graph)
# The example calls vkCmdDraw itself, so it finds and links the loader; the graph does not need it.
find_package(Vulkan 1.3 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE xilight::graph Vulkan::Vulkan)
