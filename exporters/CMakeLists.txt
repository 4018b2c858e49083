# Writers and readers of animators' and viewers' files. Never includes model headers.
add_library(reactgan_exporters attention_map.cpp bvh.cpp exr.cpp gltf_writer.cpp plot.cpp png.cpp stickman.cpp)
target_link_libraries(reactgan_exporters PUBLIC reactgan_core reactgan_retarget PRIVATE TinyGLTF::TinyGLTF OpenEXR::OpenEXR reactgan_warnings)
