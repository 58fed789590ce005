xilight_add_unit_test(test_graph
  SOURCES test_validate.cpp test_cull_order.cpp test_memory.cpp test_barriers.cpp test_debug.cpp
          test_persistent.cpp test_subresources.cpp test_image_types.cpp
          test_usages.cpp test_descriptors.cpp test_checked_access.cpp
          test_formats.cpp test_host_write.cpp test_docs.cpp
  LIBS xilight::graph)
# test_docs.cpp reads docs/rendergraph.md and the consumer projects' examples.
target_compile_definitions(test_graph PRIVATE XILIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
