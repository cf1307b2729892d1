#pragma once
#include <string>

#include "psph/core/units.hpp"

namespace psph {

// Dimensions of a quantity as powers of the internal mass, length and time units.
struct UnitDims {
  double mass = 0.0;
  double length = 0.0;
  double time = 0.0;
};

// Factor that converts a value in internal units to cgs: U_M^mass U_L^length U_t^time.
double cgs_conversion_factor(const UnitDims& dims, const Units& units);

// The unit part of a VarDescription, e.g. "U_M U_L^-3 [g cm^-3]" (or "[1]" when dimensionless):
// pynbody's GADGET-HDF5 reader parses U_M, U_L and U_T (time) with "^power", and checks that
// they reproduce CGSConversionFactor. Each name appears at most once and text always follows
// the last power, because pynbody drops the final character of the string before parsing it.
std::string unit_description(const UnitDims& dims);

}  // namespace psph
