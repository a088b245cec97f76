# Plumbing shared by the host tools: whole-file reads and safe output files, printable text for
# error messages, and a small SVG writer.
add_library(flipnet_tool_files STATIC file_io.cc file_bytes.cc)
target_include_directories(flipnet_tool_files PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flipnet_tool_files PRIVATE ${FLIPNET_WARNINGS})
target_link_libraries(flipnet_tool_files PUBLIC flipnet_runtime)

add_library(flipnet_printable_text STATIC printable_text.cc)
target_include_directories(flipnet_printable_text PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flipnet_printable_text PRIVATE ${FLIPNET_WARNINGS})

# Standard library only: flipnet-latency, which cross-compiles like the firmware, draws with it.
add_library(flipnet_svg_plot STATIC svg_plot.cc)
target_include_directories(flipnet_svg_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flipnet_svg_plot PRIVATE ${FLIPNET_WARNINGS})
