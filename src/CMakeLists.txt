# Layers, each knowing only the ones above it in this list:
#   math/    pure mathematics on GLM types
#   parallel/  work on several threads, its results handed on in order
#   io/      bytes in (files, standard input) and out (atomic writes), line streams,
#            the memory set aside for running out of it
#   text/    numbers, matrices, tables and JSON as text
#   obj/     OBJ files rewritten as streams
#   codec/   compressed vertex and index streams decoded (meshoptimizer, Draco): bytes
#            in, bytes out, nothing of glTF's JSON
#   gltf/    the glTF document model: GLB container, JSON, URIs, node graph
#   ops/     operations on documents (inspect, rewrite, ...)
#   report/  results rendered as JSON, text and CSV
#   cli/ commands/  argument parsing and the thin commands
add_library(shrt_math STATIC
  math/angle.cpp
  math/compose.cpp
  math/decompose.cpp
  math/euler.cpp
  math/euler_curve.cpp
  math/normal_matrix.cpp
  math/quaternion.cpp
  math/svd3.cpp
  math/transform_record.cpp
  math/transform_flags.cpp
  math/triangle_winding.cpp
  math/vertex_transform.cpp)
target_include_directories(shrt_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shrt_math PUBLIC shrt_flags glm::glm)

add_library(shrt_parallel STATIC
  parallel/run_in_order.cpp)
target_include_directories(shrt_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(shrt_parallel PUBLIC shrt_flags Threads::Threads)

add_library(shrt_text STATIC
  text/depfile.cpp
  text/json_parse.cpp
  text/json_string.cpp
  text/json_text.cpp
  text/json_writer.cpp
  text/matrix_text.cpp
  text/number_text.cpp
  text/obj_statement.cpp
  text/piece_text.cpp
  text/printable.cpp
  text/table.cpp
  text/transform_json.cpp)
target_link_libraries(shrt_text PUBLIC shrt_math shrt_parallel nlohmann_json::nlohmann_json)

add_library(shrt_io STATIC
  io/asset_kind.cpp
  io/atomic_file.cpp
  io/byte_source.cpp
  io/mapped_file.cpp
  io/memory_reserve.cpp
  io/byte_stream.cpp
  io/find_assets.cpp
  io/line_scanner.cpp
  io/obj_text_check.cpp
  io/parallel_lines.cpp)
target_include_directories(shrt_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shrt_io PUBLIC shrt_flags Threads::Threads)
# What differs between systems (io/platform.hpp), one implementation each.
if(WIN32)
  target_sources(shrt_io PRIVATE io/platform_windows.cpp)
  target_link_libraries(shrt_io PRIVATE shell32)  # CommandLineToArgvW
else()
  target_sources(shrt_io PRIVATE io/platform_posix.cpp)
endif()
if(SHRT_PORTABLE_IO)
  target_compile_definitions(shrt_io PUBLIC SHRT_PORTABLE_IO)  # the tests know it too
endif()

# OBJ files rewritten as streams: knows math, io and text, nothing of glTF.
add_library(shrt_obj STATIC
  obj/apply_obj.cpp
  obj/transform_lines.cpp)
target_link_libraries(shrt_obj PUBLIC shrt_math shrt_io shrt_text)

add_library(shrt_codec STATIC
  codec/draco_mesh.cpp
  codec/meshopt_stream.cpp)
target_include_directories(shrt_codec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Draco statically: Debian's libdraco.so also exports a tinygltf of its own, whose symbols
# would stand in for libtinygltf's in a program linking both (the tests' second reader).
target_link_libraries(shrt_codec PUBLIC shrt_flags PRIVATE meshoptimizer::meshoptimizer draco::draco_static)
add_library(shrt_gltf STATIC
  gltf/accessor.cpp
  gltf/animation_channels.cpp
  gltf/accessor_encode.cpp
  gltf/compressed_data.cpp
  gltf/data_references.cpp
  gltf/document.cpp
  gltf/embed_images.cpp
  gltf/glb.cpp
  gltf/held_buffer.cpp
  gltf/input_kind.cpp
  gltf/node_graph.cpp
  gltf/nodes_as_text.cpp
  gltf/load_node_table.cpp
  gltf/node_queries.cpp
  gltf/node_selector.cpp
  gltf/node_table.cpp
  gltf/node_transform.cpp
  gltf/repack_buffers.cpp
  gltf/resources.cpp
  gltf/save_document.cpp
  gltf/scan_node_table.cpp
  gltf/uri.cpp)
target_link_libraries(shrt_gltf PUBLIC shrt_math shrt_io shrt_text shrt_codec)

add_library(shrt_ops STATIC
  ops/apply_root.cpp
  ops/bake_accessors.cpp
  ops/bake_attributes.cpp
  ops/bake_document.cpp
  ops/bake_float_data.cpp
  ops/bake_indices.cpp
  ops/bake_keep.cpp
  ops/bake_later.cpp
  ops/bake_mesh_copies.cpp
  ops/bake_node_changes.cpp
  ops/bake_notes.cpp
  ops/bake_plan.cpp
  ops/bake_primitive_plan.cpp
  ops/bake_transforms.cpp
  ops/flatten_document.cpp
  ops/flatten_nodes.cpp
  ops/flatten_plan.cpp
  ops/inspect_animations.cpp
  ops/inspect_nodes.cpp
  ops/inspect_obj.cpp
  ops/inspect_skins.cpp
  ops/lint_animations.cpp
  ops/lint_checks.cpp
  ops/lint_input.cpp
  ops/lint_obj.cpp
  ops/lint_skins.cpp
  ops/made_later.cpp
  ops/node_outline.cpp
  ops/node_rewrite.cpp
  ops/node_text_edit.cpp
  ops/prune_nodes.cpp
  ops/rewrite_document.cpp
  ops/rewrite_nodes.cpp
  ops/rewrite_nodes_in_text.cpp)
target_link_libraries(shrt_ops PUBLIC shrt_text shrt_gltf shrt_parallel)

add_library(shrt_report STATIC
  report/animation_output.cpp
  report/bake_report.cpp
  report/flatten_report.cpp
  report/inspect_output.cpp
  report/inspect_writer.cpp
  report/lint_output.cpp
  report/skin_output.cpp
  report/transform_cells.cpp)
target_link_libraries(shrt_report PUBLIC shrt_ops)

add_library(shrt_cli STATIC
  cli/convention_options.cpp
  cli/diagnostics.cpp
  cli/free_later.cpp
  cli/input_options.cpp
  cli/lint_policy.cpp
  cli/node_selection.cpp
  cli/number_checks.cpp
  cli/output_options.cpp
  cli/parallel_files.cpp
  cli/transform_options.cpp
  commands/bake.cpp
  commands/apply.cpp
  commands/compose.cpp
  commands/decompose.cpp
  commands/flatten.cpp
  commands/inspect.cpp
  commands/lint.cpp
  commands/rewrite.cpp)
target_link_libraries(shrt_cli PUBLIC shrt_report shrt_obj CLI11::CLI11 Threads::Threads)

add_executable(shrt cli/main.cpp)
target_link_libraries(shrt PRIVATE shrt_cli)
