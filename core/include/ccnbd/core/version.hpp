#pragma once
#include <string>
namespace ccnbd
{
std::string version_string(); ///< "0.1.0 (git abc1234)"
std::string build_type();     ///< CMAKE_BUILD_TYPE
} // namespace ccnbd
