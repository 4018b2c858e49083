# Rigs and the IK fit of joint positions onto them (Eigen).
add_library(reactgan_retarget foot_contacts.cpp humanoid_fit.cpp joint_mapping.cpp rig.cpp smoothing.cpp)
target_include_directories(reactgan_retarget PUBLIC ${PROJECT_SOURCE_DIR}/retarget ${PROJECT_SOURCE_DIR})
target_link_libraries(reactgan_retarget PUBLIC reactgan_core PRIVATE reactgan_warnings)
