include(Catch)

# Unit tests: everything that runs without the real data.
add_executable(reactgan_tests
  main.cpp
  core/metrics_test.cpp
  core/body_size_test.cpp
  core/contact_metrics_test.cpp
  core/feature_metrics_test.cpp
  core/motion_test.cpp
  core/reaction_metrics_test.cpp
  core/normalisation_test.cpp
  core/skeleton_test.cpp
  core/atomic_file_test.cpp
  datasets/actor_roles_test.cpp
  datasets/folds_test.cpp
  datasets/sbu_reader_test.cpp
  datasets/hostile_input_test.cpp
  datasets/synthetic_test.cpp
  retarget/declared_humanoid_test.cpp
  retarget/humanoid_fit_test.cpp
  retarget/rig_file_checks_test.cpp
  retarget/rig_retarget_test.cpp
  retarget/skeleton_structure_test.cpp
  retarget/smoothing_test.cpp
  retarget/foot_contacts_test.cpp
  retarget/contact_solver_test.cpp
  exporters/bvh_test.cpp
  exporters/exr_test.cpp
  exporters/gltf_test.cpp
  exporters/plot_test.cpp
  exporters/threejs_bvh_test.cpp
  pipeline/reaction_pipeline_test.cpp
  pipeline/stream_resampler_test.cpp
  cli/cli_test.cpp)
target_link_libraries(reactgan_tests PRIVATE reactgan_cli_training reactgan_datasets reactgan_retarget reactgan_exporters TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json Catch2::Catch2 reactgan_warnings)
target_compile_definitions(reactgan_tests PRIVATE REACTGAN_BINARY="$<TARGET_FILE:reactgan>"
  REACTGAN_RUNTIME_EXAMPLE="$<TARGET_FILE:runtime_react>" REACTGAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(reactgan_tests reactgan reactgan-train runtime_react)
catch_discover_tests(reactgan_tests)

# Model tests: LibTorch modules, losses, training, evaluation (tiny models, few epochs).
add_executable(reactgan_model_tests
  main.cpp
  model/crossval_report_test.cpp
  model/fused_attention_test.cpp
  model/generator_test.cpp
  model/losses_test.cpp
  model/model_io_test.cpp
  model/runtime_equivalence_test.cpp
  model/training_test.cpp
  model/conditioning_test.cpp
  model/motion_gate_test.cpp
  model/hand_reach_test.cpp
  model/class_head_test.cpp
  model/return_gate_test.cpp
  model/decoder_frame_test.cpp
  model/hostile_model_test.cpp
  model/sampler_test.cpp
  model/small_gemm_test.cpp)
target_link_libraries(reactgan_model_tests PRIVATE reactgan_train Catch2::Catch2 reactgan_warnings)
target_compile_options(reactgan_model_tests PRIVATE ${TORCH_CXX_FLAGS})
target_compile_definitions(reactgan_model_tests PRIVATE
  REACTGAN_DEFAULT_SBU_DIR="${PROJECT_SOURCE_DIR}/../shared/data/sbu")
catch_discover_tests(reactgan_model_tests)

# Tests on the real SBU copy. When the data is absent the binary says so and exits 77,
# which ctest shows as skipped.
add_executable(reactgan_sbu_tests sbu_main.cpp datasets/sbu_real_data_test.cpp retarget/sbu_retarget_test.cpp
  pipeline/sbu_frame_rate_test.cpp pipeline/sbu_shipped_models_test.cpp)
target_link_libraries(reactgan_sbu_tests PRIVATE reactgan_datasets reactgan_runtime reactgan_retarget reactgan_exporters Catch2::Catch2 reactgan_warnings)
target_compile_definitions(reactgan_sbu_tests PRIVATE
  REACTGAN_DEFAULT_SBU_DIR="${PROJECT_SOURCE_DIR}/../shared/data/sbu" REACTGAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME sbu_real_data COMMAND reactgan_sbu_tests)
set_tests_properties(sbu_real_data PROPERTIES SKIP_RETURN_CODE 77)

# The LibTorch-free runtime builds on its own (the CMake option for game engines).
add_test(NAME runtime_only_build COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runtime_only_build.sh ${PROJECT_SOURCE_DIR})

# The Khronos glTF Validator (npm gltf-validator, installed by scripts/setup.sh) is the judge.
add_test(NAME gltf_validator COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gltf_validator_test.sh $<TARGET_FILE:reactgan> ${PROJECT_SOURCE_DIR})

# Assimp (Debian's assimp-utils) reads our .glb and .bvh.
add_test(NAME assimp_info COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/assimp_info_test.sh $<TARGET_FILE:reactgan>)

# The documented scripts in examples/ run.
add_test(NAME examples COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/examples_test.sh $<TARGET_FILE:reactgan> ${PROJECT_SOURCE_DIR})

# The Blender add-on in Debian's Blender, headless (installed by scripts/setup.sh).
add_test(NAME blender_addon COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_blender_tests.sh
  $<TARGET_FILE:reactgan> ${REACTGAN_BLENDER_ADDON_ZIP} ${PROJECT_SOURCE_DIR})
# Blender's own Rigify rigs (meta-rig, Basic Human, generated deform-only), glb and fbx,
# retargeted with no map; Blender reads them back and checks every limb's direction.
add_test(NAME blender_rigify_rigs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_rigify_test.sh
  $<TARGET_FILE:reactgan> ${PROJECT_SOURCE_DIR})
# Characters as other tools make them (FBX pre-rotations, IK feet hung from the root, VRM
# 1.0 and 0.x declarations, a Rigify character's deform hierarchy), with no map.
add_test(NAME blender_production_rigs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_production_rigs_test.sh
  $<TARGET_FILE:reactgan> ${PROJECT_SOURCE_DIR})
# Live: the reactor follows the actor frame by frame through the Python module; Bake = Generate.
add_test(NAME blender_live COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_live_test.sh
  $<TARGET_FILE:reactgan> ${REACTGAN_BLENDER_ADDON_ZIP} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/python)
add_test(NAME blender_addon_ui COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_blender_ui_test.sh
  $<TARGET_FILE:reactgan> ${REACTGAN_BLENDER_ADDON_ZIP} ${PROJECT_SOURCE_DIR})

# The libFuzzer targets (fuzz/), 20 s each, when clang and its fuzzer runtime are installed
# (scripts/setup.sh installs clang and libclang-rt-14-dev).
find_program(REACTGAN_CLANGXX clang++)
file(GLOB REACTGAN_LIBFUZZER /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a)
if(REACTGAN_CLANGXX AND REACTGAN_LIBFUZZER)
  add_test(NAME fuzz_short COMMAND ${PROJECT_SOURCE_DIR}/fuzz/run.sh 20)
  set_tests_properties(fuzz_short PROPERTIES ENVIRONMENT FUZZ_BUILD=${CMAKE_BINARY_DIR}/fuzz)
endif()

# No folder includes a layer above it (cmake/check_layers.cmake, also run by every build).
add_test(NAME layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.sh ${PROJECT_SOURCE_DIR})

# Every shell block of the README and docs/ runs as written.
add_test(NAME docs_blocks COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/docs_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})

# The doors for other programs (bindings/): the C API with its C and C# examples, and the
# Python module against the command line (the system's Python: Blender's).
add_test(NAME c_api COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bindings/c_api_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME csharp_signatures COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bindings/csharp_signatures_test.py ${PROJECT_SOURCE_DIR})
add_test(NAME python_module COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bindings/python_module_test.py
         ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/../shared/data/sbu)
set_tests_properties(python_module PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
add_test(NAME c_api_errors COMMAND c_api_errors_test ${PROJECT_SOURCE_DIR}/models)
