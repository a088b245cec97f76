# Plumbing shared by the host tools: safe output files.
add_library(flipnet_tool_files STATIC file_io.cc)
target_include_directories(flipnet_tool_files PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flipnet_tool_files PRIVATE ${FLIPNET_WARNINGS})
target_link_libraries(flipnet_tool_files PUBLIC flipnet_runtime)
