#pragma once
// What the fit's tests share: a parameter's entry in a fit.
#include <stdexcept>

#include "slender/calibration/parameter_fit.hpp"

namespace slender::calibration::test_fit {

inline const FittedParameter& find(const ParameterFit& fit, FitParameter p) {
  for (const auto& f : fit.parameters)
    if (f.parameter == p) return f;
  throw std::logic_error("parameter not in the fit");
}

}  // namespace slender::calibration::test_fit
