find_package(benchmark REQUIRED)

add_executable(reactgan_bench model_bench.cpp export_bench.cpp live_bench.cpp process_bench.cpp)
target_link_libraries(reactgan_bench PRIVATE reactgan_train reactgan_retarget reactgan_exporters reactgan_pipeline benchmark::benchmark reactgan_warnings)
target_compile_options(reactgan_bench PRIVATE ${TORCH_CXX_FLAGS})
add_dependencies(reactgan_bench reactgan reactgan-train)
target_compile_definitions(reactgan_bench PRIVATE REACTGAN_BINARY="$<TARGET_FILE:reactgan>"
  REACTGAN_DEFAULT_SBU_DIR="${PROJECT_SOURCE_DIR}/../shared/data/sbu" REACTGAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
