# Fuzz targets, one file each (LLVMFuzzerTestOneInput):
#   gltf_load    GLB container + glTF JSON loader, then read_accessor on every accessor
#   matrix_text  matrix text parser (decompose's input), round trip and decomposition
#   lint_obj     the OBJ scanner of lint
#   commands     inspect, lint, rewrite and bake on one asset, outputs saved to a scratch folder
#   obj_rewrite  the streamed OBJ rewriter of apply, chunked on two threads against whole
#   json_parse   the quick JSON parser against nlohmann's: the same value or declined
# A new target: NAME.cpp, seeds in seeds/NAME/ and a word in `shrt_fuzz_targets` below;
# tests/fuzz/run and .ci/run pick it up.
#
# With SHRT_FUZZ (clang only; preset `fuzz`) each target is a libFuzzer binary fuzz_NAME.
# In every other build each is linked with replay_main.cpp as fuzz_replay_NAME, and ctest
# runs it over the seeds and the regression corpus (regressions/NAME/: every input that
# once crashed, hung or leaked).
set(shrt_fuzz_targets gltf_load matrix_text lint_obj commands obj_rewrite json_parse)

set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
add_library(shrt_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(shrt_fuzz_support PUBLIC shrt_report shrt_obj)

foreach(target IN LISTS shrt_fuzz_targets)
  if(SHRT_FUZZ)
    add_executable(fuzz_${target} ${target}.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE shrt_fuzz_support)
  elseif(SHRT_BUILD_TESTS)
    add_executable(fuzz_replay_${target} ${target}.cpp replay_main.cpp)
    target_link_libraries(fuzz_replay_${target} PRIVATE shrt_fuzz_support)
    set(replay_inputs ${fuzz_dir}/seeds/${target})
    if(EXISTS ${fuzz_dir}/regressions/${target})
      list(APPEND replay_inputs ${fuzz_dir}/regressions/${target})
    endif()
    if(NOT target STREQUAL "matrix_text")
      list(APPEND replay_inputs ${CMAKE_SOURCE_DIR}/tests/data)
    endif()
    add_test(NAME fuzz.replay-${target} COMMAND fuzz_replay_${target} ${replay_inputs})
    set_tests_properties(fuzz.replay-${target} PROPERTIES LABELS fuzz)
  endif()
endforeach()
