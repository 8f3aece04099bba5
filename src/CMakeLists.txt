# Layers, each knowing only the ones above it in this list:
#   math/    pure mathematics on GLM types
#   text/    numbers and matrices as text
#   report/  decompositions rendered as JSON and text
#   cli/ commands/  argument parsing and the thin commands
add_library(shrt_math STATIC
  math/angle.cpp
  math/compose.cpp
  math/decompose.cpp
  math/euler.cpp
  math/normal_matrix.cpp
  math/quaternion.cpp
  math/transform_flags.cpp)
target_include_directories(shrt_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shrt_math PUBLIC shrt_flags glm::glm)

add_library(shrt_text STATIC
  text/json_text.cpp
  text/matrix_text.cpp
  text/number_text.cpp)
target_link_libraries(shrt_text PUBLIC shrt_math nlohmann_json::nlohmann_json)

add_library(shrt_report STATIC
  report/transform_report.cpp)
target_link_libraries(shrt_report PUBLIC shrt_text)

add_library(shrt_cli STATIC
  cli/convention_options.cpp
  cli/diagnostics.cpp
  cli/transform_options.cpp
  commands/compose.cpp
  commands/decompose.cpp)
target_link_libraries(shrt_cli PUBLIC shrt_report CLI11::CLI11)

add_executable(shrt cli/main.cpp)
target_link_libraries(shrt PRIVATE shrt_cli)
