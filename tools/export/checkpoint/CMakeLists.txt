# Checkpoint readers of the host exporter: torch.save zips, safetensors, GOPS run folders.
# Host-only code, so exceptions (ToolError) are allowed here.
if(NOT TARGET nlohmann_json::nlohmann_json)
  find_package(nlohmann_json 3 REQUIRED)
endif()
if(NOT TARGET libzip::zip)
  find_package(libzip REQUIRED)
endif()
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of the checkpoint read

add_library(flipnet_checkpoint STATIC
  checkpoint_format.cc
  checkpoint_reader.cc
  element_type.cc
  gops_run.cc
  json_depth.cc
  module_state_dict.cc
  pickle_globals.cc
  pickle_machine.cc
  pickle_torch_args.cc
  checkpoint_limits.cc
  safetensors_file.cc
  safetensors_header.cc
  sha256_hex.cc
  state_dict_entry.cc
  tensor_shape.cc
  torch_checkpoint.cc
  zip_archive.cc
)
target_include_directories(flipnet_checkpoint PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flipnet_checkpoint PRIVATE ${FLIPNET_WARNINGS})
target_link_libraries(flipnet_checkpoint
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE flipnet_tool_files flipnet_printable_text libzip::zip OpenSSL::Crypto)
