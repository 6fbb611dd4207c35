// Error types shared by every part of the toolkit.
#pragma once

#include <stdexcept>
#include <string>

namespace ccnbd
{
/// Bad input from a user file or the command line. The message names the file, line, field,
/// value and valid range; the CLI prints it and exits with status 2.
class InputError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Geometry that no specimen can have (a cut that cannot reach a0, a1 >= R, ...).
class GeometryError : public InputError
{
public:
  using InputError::InputError;
};
} // namespace ccnbd
