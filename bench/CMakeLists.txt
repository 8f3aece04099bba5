find_package(benchmark REQUIRED)

# Time per call of the math core next to GLM: bench_math --benchmark_repetitions=5
add_executable(bench_math math_bench.cpp)
target_link_libraries(bench_math PRIVATE shrt_math benchmark::benchmark glm::glm)

# Decomposition accuracy against condition number, shrt and GLM: bench_accuracy
add_executable(bench_accuracy accuracy_table.cpp)
target_link_libraries(bench_accuracy PRIVATE shrt_math glm::glm)

# make_big_scene, their generator of large glTF scenes, is defined in the top CMakeLists.txt
# (the tests use it too).

# A large OBJ file of v/vt/vn/f lines for bench/obj_apply: make_big_obj --mb M OUT
add_executable(make_big_obj make_big_obj.cpp)
target_link_libraries(make_big_obj PRIVATE shrt_flags glm::glm)

# bench/compare at SCALE=smoke without peers: a row for every scenario (ctest -L bench)
add_test(NAME bench.compare-smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_smoke.sh ${CMAKE_BINARY_DIR})
set_tests_properties(bench.compare-smoke PROPERTIES LABELS bench TIMEOUT 120)
