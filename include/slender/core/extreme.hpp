#pragma once
/// The worst value of a quantity over the steps of a plan or a run, and where it is.

namespace slender {

/// A worst (largest or least) value over the steps, the step it is at and the disk it names.
template <class T>
struct Extreme {
  T value{};
  int step = 0;  ///< index of the step
  int disk = 0;  ///< the disk it is at (0 the base disk), where the quantity has one
};

}  // namespace slender
