# libFuzzer targets for every parser of untrusted input, under ASan and UBSan, built by
# the top-level option REACTGAN_FUZZ (with clang; fuzz/run.sh does it). Only the parsers'
# sources are compiled (no LibTorch, Ceres or Assimp), so a fuzz build takes a minute.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "REACTGAN_FUZZ needs clang (libFuzzer): CXX=clang++ cmake -DREACTGAN_FUZZ=ON ...")
endif()

set(root ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
add_library(fuzz_parsers STATIC
  ${root}/core/atomic_file.cpp
  ${root}/core/body_size.cpp
  ${root}/core/error.cpp
  ${root}/core/json_depth.cpp
  ${root}/core/motion.cpp
  ${root}/core/normalisation.cpp
  ${root}/core/skeleton.cpp
  ${root}/datasets/motion_io.cpp
  ${root}/datasets/sbu_format.cpp
  ${root}/datasets/sbu_reader.cpp
  ${root}/pipeline/internal/named_motion.cpp
  ${root}/model/runtime/decoder_frame.cpp
  ${root}/model/runtime/decoder_step.cpp
  ${root}/model/runtime/lstm_weights.cpp
  ${root}/model/runtime/model_config.cpp
  ${root}/model/runtime/motion_gate.cpp
  ${root}/model/runtime/hand_reach.cpp
  ${root}/model/runtime/runtime_generator.cpp
  ${root}/model/runtime/safetensors.cpp
  ${root}/model/runtime/small_gemm.cpp
  ${root}/model/train/crossval_report.cpp
  ${root}/retarget/declared_humanoid.cpp
  ${root}/retarget/joint_mapping.cpp
  ${root}/retarget/rig.cpp
  ${root}/retarget/skeleton_structure.cpp
  ${root}/exporters/bvh.cpp)
target_include_directories(fuzz_parsers PUBLIC ${root})
target_compile_options(fuzz_parsers PUBLIC -g -O1 -fsanitize=fuzzer-no-link ${sanitizers})
target_link_libraries(fuzz_parsers PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)

foreach(name sbu_text motion_csv_json named_json bvh safetensors rig_map model_config
             crossval_json declared_humanoid)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE fuzz_parsers -fsanitize=fuzzer ${sanitizers})
endforeach()

# Rig files go on into Assimp (Debian's, not instrumented: what the sanitizers watch is the
# project's checks before it and the mapping after it).
find_package(assimp 5 CONFIG REQUIRED)
add_library(fuzz_rigs STATIC ${root}/retarget/rig_import.cpp ${root}/retarget/rig_file_checks.cpp
                             ${root}/retarget/isolated_call.cpp)
target_link_libraries(fuzz_rigs PUBLIC fuzz_parsers assimp::assimp)
add_executable(fuzz_rig_file fuzz_rig_file.cpp)
target_link_libraries(fuzz_rig_file PRIVATE fuzz_rigs -fsanitize=fuzzer ${sanitizers})
