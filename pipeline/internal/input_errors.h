#pragma once
// Errors from processing one input name it: a message that does not already carry the
// file's name gets it in front ("clip.csv: cannot tell which way the character faces..."),
// and running out of memory on it is an error about that file, not a bare std::bad_alloc.
#include <new>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace reactgan::pipeline {

template <typename Body>
void naming_input(const std::string& input, Body&& body) {
  try {
    body();
  } catch (const InputError& error) {
    if (std::string(error.what()).find(input) != std::string::npos) throw;
    throw InputError(input + ": " + error.what());
  } catch (const std::bad_alloc&) {
    throw InputError(input + ": not enough memory to process it (is it far longer than a clip?)");
  } catch (const std::length_error& error) {
    throw InputError(input + ": too large to process (" + error.what() + ")");
  } catch (const std::invalid_argument& error) {
    throw InputError(input + ": " + error.what());
  }
}

}  // namespace reactgan::pipeline
