# Rigs and the IK fit of joint positions onto them (Eigen); users' rigs through Assimp.
add_library(reactgan_retarget ceres_refine.cpp contact_solver.cpp declared_humanoid.cpp foot_contacts.cpp humanoid_fit.cpp isolated_call.cpp joint_mapping.cpp rig.cpp rig_file_checks.cpp rig_import.cpp rig_retarget.cpp skeleton_structure.cpp smoothing.cpp two_bone_ik.cpp)
target_link_libraries(reactgan_retarget PUBLIC reactgan_core reactgan_blas reactgan_gltf_first PRIVATE Ceres::ceres assimp::assimp nlohmann_json::nlohmann_json reactgan_warnings)
