/**
 * @file   vtkPointGIFormulas.h
 * @brief  C++ (GLM) view of Shaders/pointgi_formulas.glsl.
 *
 * The lighting formulas are written once, in Shaders/pointgi_formulas.glsl,
 * and compiled both into every shader and, through this header, into C++ for
 * CPU reference computations and tests. Everything lives in namespace pointgi.
 */
#ifndef vtkPointGIFormulas_h
#define vtkPointGIFormulas_h

#include <glm/glm.hpp> // vec3, dot, normalize, ... with GLSL semantics

#include "vtkPointGIFaults.h" // PGI_FAULT_* of the formula header

#define PGI_FN inline
namespace pointgi
{
using namespace glm;
#include "pointgi_formulas.glsl"
}

#endif
