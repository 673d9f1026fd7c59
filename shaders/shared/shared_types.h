// The one preamble of the headers in shaders/shared/, each read both by C++ and by GLSL (one definition of
// every binding, specialization constant and push block): GLSL's vector types as glm's in C++, constants
// that are `inline constexpr` in C++ and `const uint` / `const float` in GLSL, functions written in the
// subset both languages share (`inline` in C++), and the C++ namespace they live in.
#ifndef CHARCOAL_SHADERS_SHARED_SHARED_TYPES_H
#define CHARCOAL_SHADERS_SHARED_SHARED_TYPES_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
namespace charcoal::shader {
using vec3 = glm::vec3; // for shared functions only: a vec3 in a push block would not lay out as std430
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat3 = glm::mat3;
using mat4 = glm::mat4;
} // namespace charcoal::shader
#define CHARCOAL_SHARED_CONST inline constexpr uint32_t
#define CHARCOAL_SHARED_FLOAT inline constexpr float
#define CHARCOAL_SHARED_FUNC inline
#define CHARCOAL_SHARED_BEGIN namespace charcoal::shader {
#define CHARCOAL_SHARED_END }
#else
#define CHARCOAL_SHARED_CONST const uint
#define CHARCOAL_SHARED_FLOAT const float
#define CHARCOAL_SHARED_FUNC
#define CHARCOAL_SHARED_BEGIN
#define CHARCOAL_SHARED_END
#endif

#endif
