#pragma once
// The module's parts, each adding its classes and functions to the module (module.cpp).
#include <pybind11/pybind11.h>

namespace reactgan::python {

void bind_model(pybind11::module_& module);  // Model, Reactor (model_binding.cpp)
void bind_files(pybind11::module_& module);  // Clip, read_motion, write (file_binding.cpp)
void bind_rig(pybind11::module_& module);    // Rig, RigFit (rig_binding.cpp)

}  // namespace reactgan::python
