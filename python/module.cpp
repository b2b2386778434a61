// The module `slender`: its exceptions and the parts bound by robot_bindings.cpp,
// kinematics_bindings.cpp and statics_bindings.cpp (docs/python.md).
#include "bindings.hpp"
#include "slender/core/error.hpp"

namespace slender::python {

namespace {

// slender.Error is the base of what the library throws for bad input; ParseError (a bad robot or
// scene file: the message names file, line and key) and InvalidArgument (a bad value) are also
// ValueErrors, so `except ValueError` catches every bad input as Python code expects.
void bind_errors(py::module_& m) {
  static py::exception<Error> error(m, "Error", PyExc_ValueError);
  static py::exception<InvalidArgument> invalid(m, "InvalidArgument", error.ptr());
  static py::exception<ParseError> parse(m, "ParseError", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ParseError& e) {
      parse(e.what());
    } catch (const InvalidArgument& e) {
      invalid(e.what());
    } catch (const Error& e) {
      error(e.what());
    }
  });
}

}  // namespace

}  // namespace slender::python

PYBIND11_MODULE(slender, m) {
  namespace sp = slender::python;
  m.doc() =
      "slender: models of extra-slender tendon-driven continuum robots (docs/python.md).\n\n"
      "SI throughout: lengths in m, angles in rad, forces in N, moments in N·m, masses in kg.\n"
      "Frames: W the world, D a disk, T the tool; a transform X_AB is the pose of B in A as a\n"
      "4 × 4 homogeneous matrix. Bad input raises slender.Error (a ValueError) with the same\n"
      "message the command line gives; a solve that fails returns a result whose status says so.";
  sp::bind_errors(m);
  sp::bind_robot(m);
  sp::bind_kinematics(m);
  sp::bind_statics(m);
  sp::bind_planning(m);
  sp::bind_experiments(m);
  sp::bind_control(m);
}
