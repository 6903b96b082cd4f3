#pragma once

#include <utility>

#include <pybind11/pybind11.h>

#include "apfield/core/error.h"
#include "apfield/core/result.h"

namespace apfield::python {

/// Adds `apfield.InputError` to `module`: the ValueError raised for every bad input, with
/// `.file` (None when the error is about no file), `.line` and `.column` (0 when unknown) and
/// `.message`; its text is what the command line prints after "apfield: ".
void add_input_error(pybind11::module_& module);

/// Raises `error` in Python: InputError for bad input, KeyboardInterrupt for an interruption,
/// RuntimeError for a runtime failure, each saying what to_string(error) says.
[[noreturn]] void raise_error(const Error& error);

/// The result's value; raise_error of its error when it has none.
template <class T>
T value_or_raise(Result<T, Error> result) {
  if (!result) raise_error(result.error());
  return std::move(result).value();
}

}  // namespace apfield::python
