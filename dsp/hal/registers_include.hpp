#pragma once
// The register map header: the generated one when the build provides it (nf::regmap), else the
// temporary hand-written stand-in (removed once the generator is on main).
#if __has_include("dsp/hal/registers.hpp")
#include "dsp/hal/registers.hpp"
#else
#include "dsp/hal/detail/registers_standin.hpp"
#endif
