# Runnable examples. runtime_react links the Eigen runtime only: proof that a game can
# react without LibTorch (tests check its shared libraries).
add_executable(runtime_react runtime_react.cpp)
target_link_libraries(runtime_react PRIVATE reactgan_runtime reactgan_datasets reactgan_warnings)
