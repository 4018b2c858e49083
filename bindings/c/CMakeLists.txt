# The C API for game engines (reactgan_runtime.h): libreactgan_runtime.so over the Eigen
# runtime, no LibTorch, with a pkg-config file. Only the reactgan_* functions are exported:
# the static libraries inside stay hidden, so an engine that links its own Eigen (or
# reactgan's C++ libraries) sees no clash.
enable_language(C)  # the C example, and the header compiled as C99
include(GNUInstallDirs)
# The static libraries inside a shared one must be position-independent.
set_target_properties(reactgan_core reactgan_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(reactgan_c_api SHARED reactgan_runtime.cpp)
set_target_properties(reactgan_c_api PROPERTIES
  OUTPUT_NAME reactgan_runtime
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
  PUBLIC_HEADER reactgan_runtime.h)
target_compile_definitions(reactgan_c_api PRIVATE REACTGAN_VERSION="${PROJECT_VERSION}"
                                                  REACTGAN_BUILDING_RUNTIME)
target_link_libraries(reactgan_c_api PRIVATE reactgan_runtime reactgan_warnings
                                             "-Wl,--exclude-libs,ALL" "-Wl,--no-undefined"
                                             "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map")
set_property(TARGET reactgan_c_api APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
# An engine's code includes <reactgan_runtime.h>, as it would from an install.
target_include_directories(reactgan_c_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# The .pc file finds its prefix from where it lies, so `cmake --install --prefix P` works too.
file(RELATIVE_PATH REACTGAN_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file(reactgan_runtime.pc.in ${CMAKE_CURRENT_BINARY_DIR}/reactgan_runtime.pc @ONLY)
install(TARGETS reactgan_c_api
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/reactgan_runtime.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The example an engine programmer starts from, in C99 with every warning.
add_executable(react_csv ${PROJECT_SOURCE_DIR}/examples/c_runtime/react_csv.c)
set_target_properties(react_csv PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(react_csv PRIVATE -Wall -Wextra -pedantic-errors)
target_link_libraries(react_csv PRIVATE reactgan_c_api)

if(REACTGAN_BUILD_TESTS)
  # The contract on misuse, compiled as C99 like an engine's own code (tests/bindings).
  add_executable(c_api_errors_test ${PROJECT_SOURCE_DIR}/tests/bindings/c_api_errors_test.c)
  set_target_properties(c_api_errors_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                     C_EXTENSIONS OFF)
  target_compile_options(c_api_errors_test PRIVATE -Wall -Wextra -pedantic-errors)
  target_link_libraries(c_api_errors_test PRIVATE reactgan_c_api m)
endif()
