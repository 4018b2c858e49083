cmake_minimum_required(VERSION 3.18)
project(reactgan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(REACTGAN_RUNTIME_ONLY "Build only the LibTorch-free runtime library (for game engines)" OFF)
option(REACTGAN_BUILD_TESTS "Build the Catch2 test suite" ON)
option(REACTGAN_BUILD_BENCHMARKS "Build the Google Benchmark suite (bench/)" ON)

# All executables in one place: build/bin/reactgan and the test binaries.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Every dependency is a Debian 12 package found here; nothing is vendored or downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

# Warnings apply to our own targets only (third-party headers are SYSTEM includes).
add_library(reactgan_warnings INTERFACE)
target_compile_options(reactgan_warnings INTERFACE -Wall -Wextra)

# Eigen's GEMV and tanh vectorise to the widest instructions the compiler may use; plain
# x86-64 is SSE2 only. x86-64-v3 (AVX2, FMA: CPUs since 2013-2015) made the runtime's
# react 15% faster here. Turn it off to build for older CPUs.
option(REACTGAN_X86_64_V3 "Compile for x86-64-v3 (AVX2 + FMA)" ON)
if(REACTGAN_X86_64_V3 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(reactgan_warnings INTERFACE -march=x86-64-v3)
endif()

option(REACTGAN_FUZZ "Build only the libFuzzer targets of fuzz/ (needs clang; see fuzz/run.sh)" OFF)
if(REACTGAN_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

# The layers of DESIGN.md, checked over every include line on every build (and by a test).
add_custom_target(check_layers ALL COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                  -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
                  COMMENT "Checking that no folder includes a layer above it")

add_subdirectory(core)
add_subdirectory(model/runtime)
add_subdirectory(bindings/c)  # the C API for engines: runtime only, so it builds below too
if(REACTGAN_RUNTIME_ONLY)
  return()  # core + runtime: Eigen and nlohmann_json only, no LibTorch
endif()

find_package(CLI11 REQUIRED)
find_package(TinyGLTF REQUIRED)  # Debian ships it as a shared library: never define TINYGLTF_IMPLEMENTATION
find_package(Torch REQUIRED)  # Debian's libtorch-dev (CPU); an official CUDA LibTorch works too
find_package(OpenEXR 3 CONFIG REQUIRED)  # float32 joint textures and attention maps
find_package(assimp 5 CONFIG REQUIRED)  # users' rigs: glTF, FBX, BVH, Collada
find_package(Ceres 2 REQUIRED)  # optional IK refinement (robust, smooth, joint limits)
# Debian's libceres links ATLAS (libf77blas) directly. Loaded behind it, LibTorch's sgemm_
# would bind to ATLAS's, 4x slower than OpenBLAS (GEMM 20 instead of 91 GFLOP/s here).
# Making OpenBLAS a direct dependency of every binary that links Ceres puts it first in the
# dynamic linker's search order, so every sgemm_ (Ceres's too) is OpenBLAS's.
find_library(REACTGAN_OPENBLAS NAMES openblas libopenblas.so.0 REQUIRED)  # libopenblas0-openmp
add_library(reactgan_blas INTERFACE)
# One link item: CMake de-duplicates a library path that several targets bring, and had
# moved OpenBLAS out from between separate --no-as-needed flags, so reactgan-train dropped
# it and ran LibTorch's GEMMs on ATLAS (`train` printing its BLAS shows which).
target_link_libraries(reactgan_blas
                      INTERFACE "-Wl,--push-state,--no-as-needed,${REACTGAN_OPENBLAS},--pop-state")
# Debian's libdraco (which Assimp links) carries its own copy of tinygltf and exports its
# symbols: when libdraco comes first in a binary's search order, tinygltf::TinyGLTF calls
# bind to draco's copy, a different version of the class (reading a .glb then failed with
# "FS callback not set"). Linking libtinygltf ahead of Assimp, as for OpenBLAS above, binds
# them to the tinygltf we compiled against.
# (By path: CMake would move the imported target to its last use on the link line.)
find_library(REACTGAN_TINYGLTF NAMES tinygltf libtinygltf.so.2d REQUIRED)
add_library(reactgan_gltf_first INTERFACE)
target_link_libraries(reactgan_gltf_first INTERFACE "-Wl,--push-state,--no-as-needed"
                                                    ${REACTGAN_TINYGLTF} "-Wl,--pop-state")
add_subdirectory(datasets)
add_subdirectory(model/train)
add_subdirectory(retarget)
add_subdirectory(exporters)
add_subdirectory(pipeline)
add_subdirectory(bindings/python)  # the Python module
add_subdirectory(src/cli)
add_subdirectory(examples)
add_subdirectory(blender_addon)

# `cmake --install build --prefix P`: P/bin/reactgan (and reactgan-train, which runs the
# LibTorch commands) finds P/share/reactgan/models.
include(GNUInstallDirs)
install(TARGETS reactgan reactgan-train RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/reactgan/models
        PATTERN "classifiers" EXCLUDE)

if(REACTGAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(REACTGAN_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
