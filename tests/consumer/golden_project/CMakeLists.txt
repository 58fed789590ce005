# Another project's golden-image test, as docs/ci.md describes it: the
# installed xilight binary renders a scene and compares it with a golden.
cmake_minimum_required(VERSION 3.25)
project(golden_consumer NONE)  # no compiler: only the installed tools are used

find_package(xilight 0.1 CONFIG REQUIRED COMPONENTS tools)
enable_testing()
xilight_add_golden_test(NAME cornell_box_hard
                        SCENE ${XILIGHT_SCENE}
                        GOLDEN ${CMAKE_CURRENT_BINARY_DIR}/cornell_box_hard.png
                        ARGS --technique hard --size 64x64 --shadow-map 256)
